package org.mbcap.companion;

import org.mbcap.log.OneLineLogs;
import picocli.CommandLine;

/** Starts {@code java -jar mbcap-companion.jar}, the fleet controller CLI. */
public final class Main {

    private Main() {
    }

    /** Runs the command line and exits with its code. */
    public static void main(String[] args) {
        OneLineLogs.install();
        System.exit(commandLine().execute(args));
    }

    /** Returns the command line, for in-process tests (picocli's setOut / execute). */
    public static CommandLine commandLine() {
        CommandLine cmd = new CommandLine(new CompanionCommand());
        cmd.setCaseInsensitiveEnumValuesAllowed(true);
        ExitCodes.describe(cmd);
        cmd.setExecutionExceptionHandler((e, c, parsed) -> {
            c.getErr().println("mbcap-companion: internal error: " + e);
            e.printStackTrace(c.getErr());
            return ExitCodes.INTERNAL;
        });
        return cmd;
    }
}
