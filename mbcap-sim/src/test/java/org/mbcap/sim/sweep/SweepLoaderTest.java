package org.mbcap.sim.sweep;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.mbcap.sim.scenario.Protocol;
import org.mbcap.sim.scenario.ScenarioException;
import org.mbcap.sim.study.StudyRun;

/**
 * Sweep files (scenarios/README.md, "Sweeps"): the committed example expands to its grid in
 * the documented order, each point a checked scenario; mistakes name the file, the field and
 * the reason, before anything flies.
 */
class SweepLoaderTest {

    private static final Path EXAMPLE = Path.of("..", "scenarios", "examples",
            "sweep-loss.json");

    @Test
    void theExampleExpandsToEveryGridPointWithEverySeedFirstAxisSlowest() throws Exception {
        SweepStudy s = SweepStudy.load(EXAMPLE);
        Sweep w = s.sweep();
        assertThat(w.points()).hasSize(2 * 3 * 2 * 2);
        assertThat(w.seeds()).containsExactly(1L, 2L);
        List<StudyRun> runs = s.runs();
        assertThat(runs).hasSize(48);
        assertThat(runs.get(0).id()).isEqualTo("protocol=mbcap-e,params.riskDistance=10,"
                + "faults.beaconLoss=0,uavs.1.speed=8,seed=1");
        assertThat(runs.get(1).id()).endsWith("uavs.1.speed=8,seed=2");
        assertThat(runs.get(2).id()).endsWith("uavs.1.speed=10,seed=1");
        assertThat(runs.get(47).id()).isEqualTo("protocol=mbcap-i,params.riskDistance=40,"
                + "faults.beaconLoss=0.5,uavs.1.speed=10,seed=2");
        Sweep.Point last = w.points().get(23);
        assertThat(last.scenario().protocol()).isEqualTo(Protocol.MBCAP_I);
        assertThat(last.scenario().params().orElseThrow().riskDistance()).isEqualTo(40);
        assertThat(last.scenario().faults().beaconLoss()).isEqualTo(0.5);
        assertThat(last.scenario().uavs().get(1).speed()).isEqualTo(10);
        assertThat(last.scenario().uavs().get(0).speed()).isEqualTo(10);
        assertThat(s.recordScope()).isEqualTo("sweep-" + w.fingerprint())
                .matches("sweep-[0-9a-f]{16}");
    }

    @Test
    void objectValuesAndSeedListsWork(@TempDir Path dir) throws Exception {
        Path sweep = write(dir, """
                {"scenario": "s.json", "seeds": [7, 3],
                 "grid": {"channel": [{"model": "unrestricted"},
                                      {"model": "fixed-range", "range": 300}]}}""");
        SweepStudy s = SweepStudy.load(sweep);
        assertThat(s.runs().stream().map(StudyRun::id)).containsExactly("channel#1,seed=7",
                "channel#1,seed=3", "channel#2,seed=7", "channel#2,seed=3");
        assertThat(s.sweep().name()).isEqualTo("sweep");
        assertThat(s.sweep().points().get(1).scenario().channel().fixedRange()).isEqualTo(300);
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "{\"grid\": {}}| scenario: required",
        "{\"scenario\": \"s.json\", \"grids\": {}}| grids: unknown field",
        "{\"scenario\": \"nope.json\"}| scenario: no such file",
        "{\"scenario\": \"s.json\", \"grid\": {\"seed\": [1, 2]}}| grid.seed: seeds are the "
                + "sweep's",
        "{\"scenario\": \"s.json\", \"grid\": {\"protocol\": []}}| grid.protocol: a non-empty "
                + "list",
        "{\"scenario\": \"s.json\", \"grid\": {\"protocol\": [\"none\", \"none\"]}}| "
                + "grid.protocol: value \"none\" is listed twice",
        "{\"scenario\": \"s.json\", \"grid\": {\"uavs.5.speed\": [3]}}| grid.uavs.5.speed: "
                + "the scenario has no uavs.5 to set",
        "{\"scenario\": \"s.json\", \"grid\": {\"protocol\": [\"fast\"]}}| grid: point "
                + "protocol=fast: ",
        "{\"scenario\": \"s.json\", \"grid\": {\"uavs.1.speed\": [30]}}| uavs[1].speed: must "
                + "be within 0-15 m/s, was 30",
        "{\"scenario\": \"s.json\", \"seeds\": {\"count\": 0}}| seeds.count: must be within",
        "{\"scenario\": \"s.json\", \"seeds\": \"all\"}| seeds: a list of seeds",
        "[1]| a sweep is a JSON object",
        "{\"scenario\": | not valid JSON"})
    void aMistakeNamesTheFileTheFieldAndTheReason(String text, String says, @TempDir Path dir)
            throws IOException {
        Path sweep = write(dir, text);
        assertThatThrownBy(() -> SweepLoader.load(sweep)).isInstanceOf(ScenarioException.class)
                .hasMessageStartingWith(sweep.toString() + ": ").hasMessageContaining(says.trim());
    }

    /** Writes {@code text} as dir/sweep.json beside a copy of the example's scenario. */
    private static Path write(Path dir, String text) throws IOException {
        Files.copy(Path.of("..", "scenarios", "examples", "perpendicular.json"),
                dir.resolve("s.json"));
        return Files.writeString(dir.resolve("sweep.json"), text);
    }
}
