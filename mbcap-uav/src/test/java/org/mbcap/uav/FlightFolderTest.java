package org.mbcap.uav;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Issue 23, item 10: reusing {@code --log} wiped the previous flight's logs. */
class FlightFolderTest {

    @Test
    void aFolderHoldingAFlightIsNeverReusedTheNextFlightGoesBesideIt(@TempDir Path dir)
            throws Exception {
        Path asked = dir.resolve("current");
        assertThat(FlightFolder.claim(asked)).isEqualTo(asked);
        assertThat(FlightFolder.claim(asked)).as("still empty: reused").isEqualTo(asked);
        Files.writeString(asked.resolve("events.jsonl"), "{}\n");
        Path second = FlightFolder.claim(asked);
        assertThat(second).isEqualTo(dir.resolve("current-2"));
        assertThat(second).isDirectory();
        assertThat(FlightFolder.claim(asked)).as("-2 is claimed already")
                .isEqualTo(dir.resolve("current-3"));
        assertThat(Files.readString(asked.resolve("events.jsonl"))).isEqualTo("{}\n");
    }
}
