package org.mbcap.sim.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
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
     * MBCAP-e, 7.60 m under MBCAP-e+).
     */
    @Test
    void theOvertakerStopsForTheThirdUavOfThreeAtOnce() throws Exception {
        Scenario s = ScenarioLoader.load(Path.of("../scenarios/examples/three-at-once.json"));
        SimulationResult paper = fly(s.withProtocol(Protocol.MBCAP_E));
        SimulationResult plus = fly(s.withProtocol(Protocol.MBCAP_E_PLUS));
        assertThat(hardCollisions(paper)).isPositive();
        assertThat(paper.minSeparation()).isLessThan(HARD);
        assertThat(hardCollisions(plus)).isZero();
        assertThat(plus.minSeparation()).isGreaterThan(7.0);
        assertThat(plus.allFinished()).isTrue();
        assertThat(RunMetrics.of(plus).fleet().deadlocksFailed()).isZero();
    }

    /**
     * Rules watchAll, stoppedIsObstacle and signalForMe together: four headings on one crossing
     * (measured: 1.71 m under MBCAP-e, 7.58 m under MBCAP-e+).
     */
    @Test
    void fourUavsFromFourHeadingsPassWithoutCollision() throws Exception {
        Scenario s = resource("four-headings");
        SimulationResult paper = fly(s.withProtocol(Protocol.MBCAP_E));
        SimulationResult plus = fly(s.withProtocol(Protocol.MBCAP_E_PLUS));
        assertThat(hardCollisions(paper)).isPositive();
        assertThat(paper.minSeparation()).isLessThan(HARD);
        assertThat(hardCollisions(plus)).isZero();
        assertThat(plus.minSeparation()).isGreaterThan(7.0);
        assertThat(plus.allFinished()).isTrue();
    }

    /**
     * Rule avoidLanding: a UAV holding at its mission's end is an obstacle; the passing UAV
     * stops, the holder moves ds off its path, and it passes (measured: 0.51 m under MBCAP-e,
     * which does not count it since the holder "lands"; 7.58 m under MBCAP-e+).
     */
    @Test
    void aUavHoldingAtItsMissionEndIsAvoided() throws Exception {
        Scenario s = resource("hold-at-end");
        SimulationResult paper = fly(s.withProtocol(Protocol.MBCAP_E));
        SimulationResult plus = fly(s.withProtocol(Protocol.MBCAP_E_PLUS));
        assertThat(hardCollisions(paper)).isPositive();
        assertThat(paper.minSeparation()).isLessThan(HARD);
        assertThat(hardCollisions(plus)).isZero();
        assertThat(plus.minSeparation()).isGreaterThan(7.0);
        assertThat(RunMetrics.of(plus).fleet().deadlocksFailed()).isZero();
        // The passer finished its mission (the holder hovers to the time limit).
        assertThat(plus.uavs().get(1).finishedAt()).isLessThan(s.timeLimit());
    }

    private static Scenario resource(String name) throws ScenarioException {
        return ScenarioLoader.load(Path.of("src/test/resources/plus/" + name + ".json"));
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
