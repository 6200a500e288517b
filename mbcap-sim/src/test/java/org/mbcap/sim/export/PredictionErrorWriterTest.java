package org.mbcap.sim.export;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PredictionErrorWriterTest {

    @TempDir
    Path dir;

    @Test
    void writesBothCsvsNamedAfterTheUav() throws IOException {
        PredictionErrors errors = PredictionError.compute(PredictionErrorTest.straight(4),
                List.of(PredictionErrorTest.beacon(4, 2, 3, 1.0),
                        PredictionErrorTest.beacon(4, 3.5, 3, 0.25)), 0.5);

        List<Path> files = PredictionErrorWriter.write(errors, dir);

        assertThat(files).extracting(p -> p.getFileName().toString())
                .containsExactly("4_error_per_beacon.csv", "4_error_per_time.csv");
        assertThat(Files.readAllLines(files.get(0), StandardCharsets.UTF_8)).containsExactly(
                "t(s),max(m),mean(m)",
                "2.000000000,1.000,1.000",
                "3.500000000,0.250,0.250");
        assertThat(Files.readAllLines(files.get(1), StandardCharsets.UTF_8)).containsExactly(
                "k,horizon(s),max(m),mean(m),samples",
                "0,0,1.000,0.625,2",
                "1,0.5,1.000,0.625,2",
                "2,1,1.000,0.625,2");
    }
}
