package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.concurrent.Callable;

/** What every mission-reader fuzz harness checks of one input. */
final class MissionReadersFuzzSupport {

    private MissionReadersFuzzSupport() {
    }

    /**
     * Runs {@code read} on {@code input}: it returns a mission or throws a
     * {@link MissionFormatException} that names a line of the input (or 0) and a reason; any
     * other exception escapes and is a finding.
     */
    static void check(byte[] input, Callable<?> read) throws Exception {
        try {
            assertThat(read.call()).isNotNull();
        } catch (MissionFormatException e) {
            assertThat(e.line()).as(e.getMessage()).isBetween(0, input.length + 1);
            assertThat(e.reason()).isNotBlank();
        }
    }
}
