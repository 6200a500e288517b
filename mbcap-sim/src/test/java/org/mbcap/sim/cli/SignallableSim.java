package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/** A real {@code mbcap-sim} process, on this test's class path, that a test may signal. */
final class SignallableSim {

    private SignallableSim() {
    }

    /**
     * Starts {@code mbcap-sim args...} with its output in {@code log}. A JVM keeps SIGINT
     * ignored if it inherits it ignored (a build started in the background, e.g. under
     * nohup): python restores the default before exec'ing java, so SIGINT reaches the run.
     */
    static Process start(Path log, String... args) throws IOException, InterruptedException {
        Process need = new ProcessBuilder("bash", Path.of("..", "tools", "test-env", "need.sh")
                .toString(), "python3").inheritIO().start();
        assertThat(need.waitFor()).as("python3 there or installed by need.sh").isZero();
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> command = new ArrayList<>(List.of("python3", "-c",
                "import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL); "
                        + "os.execv(sys.argv[1], sys.argv[1:])", java, "-cp",
                System.getProperty("java.class.path"), Main.class.getName()));
        command.addAll(List.of(args));
        return new ProcessBuilder(command).redirectErrorStream(true)
                .redirectOutput(log.toFile()).start();
    }
}
