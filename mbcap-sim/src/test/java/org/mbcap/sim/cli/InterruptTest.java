package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** A real mbcap-sim process stopped by a signal still leaves complete, parseable outputs. */
class InterruptTest {

    private static final ObjectMapper JSON = new ObjectMapper();

    @ParameterizedTest(name = "SIG{0}")
    @CsvSource({"INT, 130", "TERM, 143"})
    void aSignalledRunWritesItsOutputs(String signal, int exitCode, @TempDir Path dir)
            throws Exception {
        Path scenario = dir.resolve("long.json");
        Files.writeString(scenario, "{\"name\": \"long\", \"timeLimit\": 36000, "
                + "\"randomFleet\": {\"uavs\": 200, \"waypoints\": 200}}");
        Path out = dir.resolve("out");
        // --outputs all: from 50 UAVs a run writes report and KMZ only by default (issue 22,
        // run --outputs); a signalled run must still write every output it was asked for.
        Process p = SignallableSim.start(dir.resolve("log.txt"), "run", scenario.toString(),
                "--outputs", "all", "--out", out.toString());
        try {
            // Wait until the run is under way: the manifest exists and some time has flown.
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
            while (!(Files.exists(out.resolve("run.json"))
                    && Files.readString(dir.resolve("log.txt")).contains("real time"))
                    && System.nanoTime() < deadline) {
                Thread.sleep(100);
            }
            assertThat(p.isAlive()).as("still running").isTrue();
            new ProcessBuilder("kill", "-" + signal, Long.toString(p.pid())).start().waitFor();
            assertThat(p.waitFor(60, TimeUnit.SECONDS)).as("exited").isTrue();
        } finally {
            p.destroyForcibly();
        }
        assertThat(p.exitValue()).isEqualTo(exitCode);
        JsonNode metrics = JSON.readTree(out.resolve("metrics.json").toFile());
        assertThat(metrics.get("fleet").get("interrupted").asBoolean()).isTrue();
        assertThat(metrics.get("fleet").get("simulatedSeconds").asDouble()).isPositive()
                .isLessThan(36000);
        assertThat(metrics.get("uavs")).hasSize(200);
        JsonNode manifest = JSON.readTree(out.resolve("run.json").toFile());
        assertThat(manifest.get("run").get("interrupted").asBoolean()).isTrue();
        List<String> events = Files.readAllLines(out.resolve("events.jsonl"));
        assertThat(events).isNotEmpty();
        for (String line : events) {
            assertThat(JSON.readTree(line).has("t")).isTrue();  // every line parses whole
        }
        assertThat(out.resolve("report.html")).isNotEmptyFile();
        assertThat(out.resolve("paths" + File.separator + "1_path.csv")).isNotEmptyFile();
        assertThat(Files.readString(dir.resolve("log.txt"))).contains("Interrupted after");
    }
}
