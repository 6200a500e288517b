package org.mbcap.uav;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.File;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

/**
 * Issue 23, attack 1: a jar that ran out of memory flew on with dead protocol threads, hung and
 * ignored SIGTERM. With HeapGuard a JVM out of memory exits at once with its own code, whether
 * the error reaches a thread's top or is swallowed by an executor; without it the JVM lives on.
 * Real child JVMs in a 32 MB heap.
 */
class HeapGuardTest {

    private static Process leak(String where, String guard) throws Exception {
        String cp = Path.of("target", "test-classes") + File.pathSeparator
                + Path.of("target", "classes");
        return new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java")
                .toString(), "-Xmx32m", "-cp", cp, LeakMain.class.getName(), where, guard)
                .redirectErrorStream(true).start();
    }

    private static String output(Process p) throws Exception {
        return new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
    }

    @Test
    void outOfMemoryInAThreadOrSwallowedByAnExecutorExitsAtOnceWithItsOwnCode()
            throws Exception {
        for (String where : List.of("thread", "swallowed")) {
            Process p = leak(where, "guard");
            try {
                assertThat(p.waitFor(30, TimeUnit.SECONDS)).as(where + ": exited").isTrue();
                assertThat(p.exitValue()).as(where).isEqualTo(ExitCodes.OUT_OF_MEMORY);
                assertThat(output(p)).as(where).contains("mbcap-uav: out of memory: exiting "
                        + "with code 10");
            } finally {
                p.destroyForcibly();
            }
        }
    }

    @Test
    void withoutTheGuardAJvmOutOfMemoryLivesOnWithADeadThread() throws Exception {
        Process p = leak("swallowed", "none");
        try {
            assertThat(p.waitFor(8, TimeUnit.SECONDS)).as("still alive, doing nothing")
                    .isFalse();
        } finally {
            p.destroyForcibly().waitFor(5, TimeUnit.SECONDS);
        }
    }
}
