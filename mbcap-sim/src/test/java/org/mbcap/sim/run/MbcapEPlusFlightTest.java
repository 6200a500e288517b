package org.mbcap.sim.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.mbcap.log.JsonlEventLog;
import org.mbcap.sim.scenario.Protocol;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioException;
import org.mbcap.sim.scenario.ScenarioLoader;
import org.mbcap.sim.world.CollisionMonitor;

/**
 * MBCAP-e+ (issue 20, docs/mbcap-e-plus.md) in fast-time flights: each scenario has a hard
 * collision (closer than the monitor's 4 m, within its 20 m vertical) under MBCAP-e and none
 * under MBCAP-e+. Hard collisions are counted here with landing UAVs included. The rules one
 * at a time are stepped in mbcap-core's PlusRulesTest.
 */
class MbcapEPlusFlightTest {

    private static final double HARD = 4.0;

    /**
     * Rule watchAll (with signalForMe): the overtaker sees the third UAV waiting for it, where
     * MBCAP-e sees it only back in Normal, inside its braking distance (measured: 0.10 m under
     * MBCAP-e, 7.61 m under MBCAP-e+).
     */
    @Test
    void theOvertakerStopsForTheThirdUavOfThreeAtOnce() throws Exception {
        Scenario s = ScenarioLoader.load(Path.of("../scenarios/examples/three-at-once.json"));
        SimulationResult plus = collidesUnderMbcapEOnly(s);
        assertThat(plus.allFinished()).isTrue();
        assertThat(RunMetrics.of(plus).fleet().deadlocksFailed()).isZero();
    }

    /**
     * Rules watchAll, stoppedIsObstacle and signalForMe together: four headings on one crossing
     * (measured: 0.09 m and two hard collisions under MBCAP-e, 7.59 m under MBCAP-e+).
     */
    @Test
    void fourUavsFromFourHeadingsPassWithoutCollision() throws Exception {
        Scenario s = resource("four-headings");
        SimulationResult plus = collidesUnderMbcapEOnly(s);
        assertThat(plus.allFinished()).isTrue();
    }

    /**
     * A family of four-heading convergences (UAVs 2-4 taking off 0-17 s after UAV 1; 64 were
     * flown: 30 collide hard under MBCAP-e, none under MBCAP-e+), eight of those that collide
     * under MBCAP-e (min separation 0.00-3.40 m).
     */
    @ParameterizedTest(name = "take-offs {0} s")
    @ValueSource(strings = {
        "0/0/17", "0/5/10", "0/10/17", "5/10/5", "5/10/17", "10/5/0", "10/10/10", "17/10/17"})
    void fourHeadingConvergencesWithStaggeredTakeOffs(String delays) throws Exception {
        String[] d = delays.split("/");
        Scenario s = ScenarioLoader.parse(Path.of("four-" + delays.replace('/', '-') + ".json"),
                FOUR_HEADINGS.formatted(d[0], d[1], d[2]));
        SimulationResult paper = fly(s.withProtocol(Protocol.MBCAP_E));
        SimulationResult plus = fly(s.withProtocol(Protocol.MBCAP_E_PLUS));
        assertThat(hardCollisions(paper)).isPositive();
        assertThat(hardCollisions(plus)).isZero();
        assertThat(plus.minSeparation()).isGreaterThan(HARD);
        assertThat(plus.allFinished()).isTrue();
        assertThat(RunMetrics.of(plus).fleet().deadlocksFailed()).isZero();
    }

    private static final String FOUR_HEADINGS = """
            {"name": "four", "seed": 1, "altitude": 30, "timeLimit": 400, "uavs": [
              {"id": 1, "speed": 10, "waypoints": [{"east": -150, "north": 0},
                {"east": 150, "north": 0}]},
              {"id": 2, "speed": 10, "startDelay": %s, "waypoints": [{"east": 0, "north": -150},
                {"east": 0, "north": 150}]},
              {"id": 3, "speed": 10, "startDelay": %s, "waypoints": [{"east": 150, "north": 0},
                {"east": -150, "north": 0}]},
              {"id": 4, "speed": 10, "startDelay": %s, "waypoints": [{"east": 0, "north": 150},
                {"east": 0, "north": -150}]}
            ]}""";

    /**
     * Rule avoidLanding: a UAV holding at its mission's end is an obstacle; the passing UAV
     * stops, the holder moves ds off its path, and it passes (measured: 0.51 m under MBCAP-e,
     * which does not count it since the holder "lands"; 7.58 m under MBCAP-e+).
     */
    @Test
    void aUavHoldingAtItsMissionEndIsAvoided() throws Exception {
        Scenario s = resource("hold-at-end");
        SimulationResult plus = collidesUnderMbcapEOnly(s);
        assertThat(RunMetrics.of(plus).fleet().deadlocksFailed()).isZero();
        // The passer finished its mission (the holder hovers to the time limit).
        assertThat(plus.uavs().get(1).finishedAt()).isLessThan(s.timeLimit());
    }

    /** Beacon jitter draws from the run's seed: the same seed flies the same run. */
    @Test
    void theSameSeedGivesTheSameRunWithJitteredBeacons() throws Exception {
        Scenario s = resource("four-headings").withProtocol(Protocol.MBCAP_E_PLUS);
        String a = events(s);
        assertThat(events(s)).isEqualTo(a);
        assertThat(events(s.withSeed(2))).isNotEqualTo(a);
    }

    private static String events(Scenario s) throws Exception {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (JsonlEventLog log = new JsonlEventLog(bytes, 0, JsonlEventLog.Flush.BUFFERED)) {
            new Simulation(s, new RunOptions(1, false, Optional.of(log), Optional.empty(),
                    () -> false)).run();
        }
        return bytes.toString(StandardCharsets.UTF_8);
    }

    private static Scenario resource(String name) throws ScenarioException {
        return ScenarioLoader.load(Path.of("src/test/resources/plus/" + name + ".json"));
    }

    /**
     * Flies {@code s} under MBCAP-e, checks it collides hard there, then under MBCAP-e+,
     * checks it keeps more than 7 m (ds less its margin), and returns the MBCAP-e+ run.
     */
    private static SimulationResult collidesUnderMbcapEOnly(Scenario s) {
        SimulationResult paper = fly(s.withProtocol(Protocol.MBCAP_E));
        SimulationResult plus = fly(s.withProtocol(Protocol.MBCAP_E_PLUS));
        assertThat(hardCollisions(paper)).isPositive();
        assertThat(paper.minSeparation()).isLessThan(HARD);
        assertThat(hardCollisions(plus)).isZero();
        assertThat(plus.minSeparation()).isGreaterThan(7.0);
        return plus;
    }

    private static SimulationResult fly(Scenario s) {
        return new Simulation(s, RunOptions.quiet()).run();
    }

    /** Hard collision events, those with a landing UAV included. */
    private static long hardCollisions(SimulationResult r) {
        return r.collisions().stream()
                .filter(e -> e.severity() == CollisionMonitor.Severity.HARD).count();
    }
}
