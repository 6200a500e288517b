package org.mbcap.companion;

import java.io.IOException;
import java.io.PrintWriter;
import java.util.Optional;
import java.util.concurrent.Callable;
import org.mbcap.control.FleetKeyException;
import org.mbcap.control.InboxStats;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** What every command that talks to the fleet shares: the link options, --json, the errors. */
abstract class LinkCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Mixin
    LinkOptions link;

    @Option(names = "--json", description = "Print JSON (one object a line) for scripts.")
    boolean json;

    @Override
    public final Integer call() throws IOException {
        Optional<String> bad = invalid();
        if (bad.isPresent()) {
            err().println("mbcap-companion: " + bad.get());
            return ExitCodes.USAGE;
        }
        FleetLink l;
        try {
            l = link.open();
        } catch (LinkOptions.UsageException e) {
            err().println("mbcap-companion: " + e.getMessage());
            return ExitCodes.USAGE;
        } catch (FleetKeyException e) {
            err().println("mbcap-companion: " + e.getMessage());
            return ExitCodes.BAD_INPUT;
        } catch (IOException e) {
            err().println("mbcap-companion: " + e.getMessage());
            return ExitCodes.UNAVAILABLE;
        }
        try (l) {
            if (l.security().isInsecure()) {
                err().println("mbcap-companion: INSECURE: commands go unsigned, status is not "
                        + "checked");
            }
            int code = run(l);
            reportDrops(l.stats());
            return code;
        }
    }

    /** Returns why the command's own options are refused, before the link is opened. */
    Optional<String> invalid() {
        return Optional.empty();
    }

    /** Does the command's work on the open link and returns the exit code. */
    abstract int run(FleetLink l) throws IOException;

    PrintWriter out() {
        return spec.commandLine().getOut();
    }

    PrintWriter err() {
        return spec.commandLine().getErr();
    }

    /** Tells the pilot about messages dropped: another fleet's key, a forger, stale clocks. */
    private void reportDrops(InboxStats s) {
        if (s.droppedTotal() > 0) {
            StringBuilder b = new StringBuilder("mbcap-companion: dropped " + s.droppedTotal()
                    + " control message(s):");
            s.dropped().forEach((reason, n) -> {
                if (n > 0) {
                    b.append(' ').append(reason).append('=').append(n);
                }
            });
            err().println(b);
        }
        err().flush();
    }
}
