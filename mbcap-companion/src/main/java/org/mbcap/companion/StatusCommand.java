package org.mbcap.companion;

import java.io.IOException;
import java.util.Optional;
import org.mbcap.control.StatusReport;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code status}: the fleet's status once, or live with {@code --watch} like top. */
@Command(name = "status", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = {"Shows every UAV's status: state, protocol state (paper Fig. 2) and the "
                + "UAV it avoids, flight mode, position, speed, battery, peers, age.",
            "With --watch the table is redrawn in place every second until Ctrl-C; a UAV "
                + "silent for 3 s is marked STALE."})
final class StatusCommand extends LinkCommand {

    private static final String CLEAR = "\u001b[H\u001b[2J";

    @Option(names = "--watch", description = "Redraw the table every second (with --json: "
            + "print one line a second).")
    boolean watch;

    @Option(names = "--for", paramLabel = "SECONDS", description = "With --watch: stop after "
            + "this long (default: until Ctrl-C).")
    Double duration;

    @Option(names = "--listen", paramLabel = "SECONDS", description = "Without --watch: how "
            + "long to listen (default: ${DEFAULT-VALUE}).", defaultValue = "2.5")
    double listen;

    private int port;

    @Override
    Optional<String> invalid() {
        Optional<String> l = Seconds.check("--listen", listen, Seconds.HOUR);
        return l.isPresent() || duration == null ? l
                : Seconds.check("--for", duration, Seconds.WEEK);
    }

    @Override
    int run(FleetLink l) throws IOException {
        port = l.port();
        if (!watch) {
            FleetView view = DiscoverCommand.listen(l, Math.round(listen * 1000));
            print(view, System.nanoTime(), false);
            return view.isEmpty() ? ExitCodes.NO_ANSWER : ExitCodes.OK;
        }
        FleetView view = new FleetView();
        long start = System.nanoTime();
        long end = duration == null ? Long.MAX_VALUE : start + Math.round(duration * 1e9);
        long nextFrame = start + 1_000_000_000L;
        while (!Thread.currentThread().isInterrupted()) {
            long now = System.nanoTime();
            if (now >= end) {
                break;
            }
            if (now >= nextFrame) {
                print(view, now, true);
                nextFrame += 1_000_000_000L;
                continue;
            }
            Optional<FleetLink.Heard> h = l.receive(Math.max(1, (Math.min(nextFrame, end) - now)
                    / 1_000_000L));
            if (h.isPresent() && h.get().envelope().message() instanceof StatusReport s) {
                view.heard(h.get().envelope().senderId(), s, h.get().from(), h.get().atNanos());
            }
        }
        return view.isEmpty() ? ExitCodes.NO_ANSWER : ExitCodes.OK;
    }

    private void print(FleetView view, long now, boolean live) {
        if (json) {
            out().println(Json.object().put("command", "status").put("time",
                    System.currentTimeMillis()).set("uavs", StatusTable.json(view.rows(), now)));
        } else {
            if (live) {
                out().print(CLEAR);
                out().println("mbcap-companion status --watch (Ctrl-C to quit), "
                        + java.time.LocalTime.now().withNano(0) + ", " + view.rows().size()
                        + " UAV(s)");
            }
            out().print(StatusTable.status(view.rows(), now));
            if (view.isEmpty()) {
                out().println("(no UAV heard yet on UDP port " + port + ")");
            }
        }
        out().flush();
    }
}
