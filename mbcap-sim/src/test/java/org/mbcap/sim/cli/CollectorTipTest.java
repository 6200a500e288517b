package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.sim.cli.CliRun.run;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A large fast-time run on G1 says how to fly it faster; nothing else does. */
class CollectorTipTest {

    @Test
    void onlyALargeFastTimeRunOnG1GetsTheTip() {
        assertThat(CollectorTip.forRun(1000, true, "G1", true)).hasValueSatisfying(t ->
                assertThat(t).contains("1000 UAVs", BenchFork.THROUGHPUT_COLLECTOR,
                        BenchFork.HUGE_PAGES));
        assertThat(CollectorTip.forRun(1000, true, "G1", false)).hasValueSatisfying(t ->
                assertThat(t).contains(BenchFork.THROUGHPUT_COLLECTOR)
                        .doesNotContain(BenchFork.HUGE_PAGES));
        assertThat(CollectorTip.forRun(CollectorTip.FROM_UAVS, true, "G1", true)).isPresent();
        assertThat(CollectorTip.forRun(CollectorTip.FROM_UAVS - 1, true, "G1", true)).isEmpty();
        assertThat(CollectorTip.forRun(1000, false, "G1", true)).as("real time").isEmpty();
        assertThat(CollectorTip.forRun(1000, true, "Parallel", true)).isEmpty();
        assertThat(CollectorTip.forRun(1000, true, "Serial", true)).isEmpty();
    }

    @Test
    void runPrintsItForARandomFleetOfTwoHundred(@TempDir Path dir) throws Exception {
        Path s = dir.resolve("fleet.json");
        Files.writeString(s, "{\"name\": \"fleet\", \"timeLimit\": 2, \"randomFleet\": "
                + "{\"uavs\": 200}}");
        CliRun o = run("run", s.toString(), "--no-report", "--out", dir.resolve("o").toString());
        assertThat(o.code()).as(o.err()).isZero();
        // The suite's JVM names no collector: on this machine that is G1, elsewhere maybe not.
        if (BenchFork.collector().equals("G1")) {
            assertThat(o.err()).contains("tip: 200 UAVs fly about a quarter faster");
        } else {
            assertThat(o.err()).doesNotContain("tip:");
        }
    }
}
