package org.mbcap.sim.cli;

import java.io.PrintWriter;
import java.io.StringWriter;
import picocli.CommandLine;

/**
 * One {@code mbcap-sim} command run in-process (picocli's setOut/setErr/execute), as the
 * style guide asks of CLI tests: its exit code and what it printed.
 */
record CliRun(int code, String out, String err) {

    /** Runs {@code mbcap-sim args...} and returns what it did. */
    static CliRun run(String... args) {
        CommandLine cmd = Main.commandLine();
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        cmd.setOut(new PrintWriter(out));
        cmd.setErr(new PrintWriter(err));
        int code = cmd.execute(args);
        return new CliRun(code, out.toString(), err.toString());
    }
}
