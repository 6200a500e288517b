package org.mbcap.log;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

/** A log record is one line, in a fresh JVM as the CLIs start (the format is read once). */
class OneLineLogsTest {

    /** What a CLI's main does first, then a record through System.Logger. */
    public static final class Probe {
        /** Installs the format and logs one record. */
        public static void main(String[] args) {
            OneLineLogs.install();
            System.getLogger("org.mbcap.probe").log(System.Logger.Level.WARNING,
                    "control protocol unsigned");
        }
    }

    @Test
    void aRecordIsOneLineWithTimeLevelLoggerAndMessage() throws Exception {
        Process p = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java")
                .toString(), "-cp", System.getProperty("java.class.path"),
                Probe.class.getName()).redirectErrorStream(true).start();
        assertThat(p.waitFor(60, TimeUnit.SECONDS)).isTrue();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        // Not a terminal here: no line clearing, just the line.
        assertThat(out).matches("\\d\\d:\\d\\d:\\d\\d WARNING org\\.mbcap\\.probe: control"
                + " protocol unsigned\\R");
    }
}
