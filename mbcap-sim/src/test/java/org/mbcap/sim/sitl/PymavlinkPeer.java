package org.mbcap.sim.sitl;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * pymavlink, the MAVLink implementation nobody here wrote, as a test peer: the pinned venv from
 * {@code tools/test-env/pymavlink-venv.sh} (created under target/ on first use, never skipped:
 * a missing python fails the test), and a way to run a script of src/test/resources/sitl.
 */
final class PymavlinkPeer {

    /** What a script printed and how it ended. */
    record Outcome(int exitCode, String output) {

        /** Returns the last line starting with {@code prefix}, or "" if there is none. */
        String lastLine(String prefix) {
            String found = "";
            for (String line : output.split("\n")) {
                if (line.startsWith(prefix)) {
                    found = line;
                }
            }
            return found;
        }
    }

    private static final Path VENV = Path.of("target", "pymavlink-venv");
    private static final Path SCRIPTS = Path.of("src", "test", "resources", "sitl");
    private static Path python;

    private PymavlinkPeer() {
    }

    /** Returns the venv's python, creating the venv the first time. */
    static synchronized Path python() throws IOException, InterruptedException {
        if (python == null) {
            Path setup = Path.of("..", "tools", "test-env", "pymavlink-venv.sh");
            Outcome o = run(List.of("bash", setup.toString(), VENV.toAbsolutePath().toString()),
                    300);
            if (o.exitCode() != 0) {
                throw new IllegalStateException("cannot create the pymavlink venv: "
                        + o.output());
            }
            String[] lines = o.output().trim().split("\n");
            python = Path.of(lines[lines.length - 1].trim());
        }
        return python;
    }

    /** Runs {@code script} with {@code args}, at most {@code timeoutSeconds}. */
    static Outcome script(String script, long timeoutSeconds, String... args)
            throws IOException, InterruptedException {
        List<String> cmd = new ArrayList<>();
        cmd.add(python().toString());
        cmd.add("-u");
        cmd.add(SCRIPTS.resolve(script).toString());
        cmd.addAll(List.of(args));
        return run(cmd, timeoutSeconds);
    }

    /** Runs pymavlink's command-line tool {@code name} (e.g. mavlogdump.py) from the venv. */
    static Outcome tool(String name, long timeoutSeconds, String... args)
            throws IOException, InterruptedException {
        List<String> cmd = new ArrayList<>();
        cmd.add(python().toString());
        cmd.add(python().getParent().resolve(name).toString());
        cmd.addAll(List.of(args));
        return run(cmd, timeoutSeconds);
    }

    private static Outcome run(List<String> cmd, long timeoutSeconds)
            throws IOException, InterruptedException {
        Path log = Files.createTempFile("pymavlink-", ".log");
        try {
            Process p = new ProcessBuilder(cmd).redirectErrorStream(true)
                    .redirectOutput(log.toFile()).start();
            if (!p.waitFor(timeoutSeconds, TimeUnit.SECONDS)) {
                p.destroyForcibly().waitFor();
                return new Outcome(-1, Files.readString(log, StandardCharsets.UTF_8)
                        + "\n(killed after " + timeoutSeconds + " s)");
            }
            return new Outcome(p.exitValue(), Files.readString(log, StandardCharsets.UTF_8));
        } finally {
            Files.deleteIfExists(log);
        }
    }
}
