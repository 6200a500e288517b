package org.mbcap.sim.scenario;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvFileSource;
import org.mbcap.sim.radio.RangeModel;
import org.mbcap.sim.sweep.Sweep;
import org.mbcap.sim.sweep.SweepLoader;

/** Bad scenarios are refused before the run, naming file, field and reason. */
class ScenarioLoaderTest {

    private static final Path FILE = Path.of("test.json");
    private static final String UAVS = "\"uavs\": [{\"id\": 1, \"speed\": 10, \"waypoints\": "
            + "[{\"east\": 0, \"north\": 0}, {\"east\": 100, \"north\": 0}]}]";

    private static Scenario parse(String json) throws ScenarioException {
        return ScenarioLoader.parse(FILE, json);
    }

    @Test
    void everyExampleScenarioLoads() throws Exception {
        try (var files = Files.list(Path.of("../scenarios/examples"))) {
            for (Path p : files.filter(f -> f.toString().endsWith(".json")).toList()) {
                if (Files.readString(p).contains("\"grid\"")) {
                    // A sweep (issue 21): a scenario plus overrides; its scenario must load.
                    Sweep sweep = SweepLoader.load(p);
                    assertThat(sweep.name()).isNotBlank();
                    assertThat(ScenarioLoader.load(sweep.scenarioFile()).name()).isNotBlank();
                    continue;
                }
                Scenario s = ScenarioLoader.load(p);
                assertThat(s.name()).isNotBlank();
                assertThat(s.uavs().isEmpty()).isEqualTo(s.randomFleet().isPresent());
            }
        }
    }

    @Test
    void aMinimalScenarioGetsTheDefaults() throws Exception {
        Scenario s = parse("{\"name\": \"x\", " + UAVS + "}");
        assertThat(s.seed()).isEqualTo(1);
        assertThat(s.protocol()).isEqualTo(Protocol.MBCAP_E);
        assertThat(s.channel().rangeModel()).isEqualTo(RangeModel.FIXED_RANGE);
        assertThat(s.uavs().get(0).mission().items()).hasSize(3);  // take-off, waypoint, land
    }

    /** One refused scenario per line of {@code scenarios/rejections.psv}. */
    @ParameterizedTest(name = "{0}")
    @CsvFileSource(resources = "/scenarios/rejections.psv", delimiter = '|',
            maxCharsPerColumn = 10_000)
    void rejectsWithFieldAndReason(String what, String json, String field, String reason) {
        String text = json.replace("UAVS", UAVS);
        assertThatThrownBy(() -> parse(text)).as(what)
                .isInstanceOfSatisfying(ScenarioException.class, e -> {
                    assertThat(e.file()).isEqualTo(FILE);
                    assertThat(e.field()).isEqualTo(field == null ? "" : field);
                    assertThat(e.reason()).contains(reason);
                    assertThat(e.getMessage()).startsWith("test.json: ");
                });
    }

    @Test
    void invalidJsonNamesTheLine() {
        assertThatThrownBy(() -> parse("{\n\"name\": \"x\",\n\"seed\": ,\n}"))
                .isInstanceOf(ScenarioException.class).hasMessageContaining("line 3");
    }

    @Test
    void aMissingMissionFileIsNamed(@TempDir Path dir) throws Exception {
        Path scenario = dir.resolve("s.json");
        Files.writeString(scenario, "{\"name\": \"x\", \"uavs\": [{\"id\": 1, \"speed\": 5, "
                + "\"mission\": \"nowhere.waypoints\"}]}");
        assertThatThrownBy(() -> ScenarioLoader.load(scenario))
                .isInstanceOfSatisfying(ScenarioException.class, e -> {
                    assertThat(e.field()).isEqualTo("uavs[0].mission");
                    assertThat(e.reason()).contains("nowhere.waypoints").contains("cannot read");
                });
    }

    @Test
    void aBadMissionFileIsNamedWithItsLine(@TempDir Path dir) throws Exception {
        Files.writeString(dir.resolve("m.waypoints"), "QGC WPL 110\n"
                + "0\t1\t0\t16\t0\t0\t0\t0\t39.48\t-0.34\t0\t1\n"
                + "1\t0\t3\t22\t0\t0\t0\t0\t39.48\t-0.34\t20\t1\n"
                + "2\t0\t3\t177\t0\t0\t0\t0\t39.48\t-0.34\t20\t1\n");
        Path scenario = dir.resolve("s.json");
        Files.writeString(scenario, "{\"name\": \"x\", \"uavs\": [{\"id\": 1, \"speed\": 5, "
                + "\"mission\": \"m.waypoints\"}]}");
        assertThatThrownBy(() -> ScenarioLoader.load(scenario))
                .hasMessageContaining("m.waypoints:4:").hasMessageContaining("177");
    }

    @Test
    void aMissingScenarioFileIsNamed() {
        assertThatThrownBy(() -> ScenarioLoader.load(Path.of("no/such.json")))
                .hasMessage("no/such.json: no such file");
    }
}
