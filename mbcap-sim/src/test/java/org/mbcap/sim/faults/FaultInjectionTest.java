package org.mbcap.sim.faults;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.sim.engine.RandomStreams;
import org.mbcap.sim.export.StateSpan;
import org.mbcap.sim.run.RunOptions;
import org.mbcap.sim.run.Simulation;
import org.mbcap.sim.run.SimulationResult;
import org.mbcap.sim.scenario.FaultSpec;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioLoader;
import org.mbcap.sim.world.CollisionMonitor;

/**
 * Each injected fault does what it says (issue 7): the loss models lose the share they claim,
 * outages and clock jumps start and end when told, and in a flown encounter a dead radio, a
 * dropped flight-controller link and a non-cooperative UAV change what the protocol can do.
 */
class FaultInjectionTest {

    private static final long[] IDS = {1, 2};
    private static final String FACE_TO_FACE = "{\"name\": \"f2f\", \"seed\": 4, \"uavs\": ["
            + "{\"id\": 1, \"speed\": 10, \"waypoints\": [{\"east\": 0, \"north\": 0}, "
            + "{\"east\": 800, \"north\": 0}]}, {\"id\": 2, \"speed\": 10, \"waypoints\": "
            + "[{\"east\": 800, \"north\": 0}, {\"east\": 0, \"north\": 0}]}]";

    private static FaultSpec only(double loss, Optional<FaultSpec.BurstLoss> burst) {
        return new FaultSpec(loss, burst, Optional.empty(), Optional.empty(), Optional.empty(),
                Optional.empty(), Set.of());
    }

    @Test
    void independentLossLosesItsShare() {
        FaultInjector f = new FaultInjector(only(0.3, Optional.empty()), IDS,
                new RandomStreams(7));
        int lost = 0;
        for (int i = 0; i < 100_000; i++) {
            lost += f.lost(0, 2, i) ? 1 : 0;
        }
        assertThat(lost / 1e5).isCloseTo(0.3, within(0.01));
        assertThat(f.report().lostInjected()).isEqualTo(lost);
    }

    @Test
    void gilbertElliottLossComesInBurstsOfTheGivenMeanLength() {
        FaultInjector f = new FaultInjector(only(0, Optional.of(new FaultSpec.BurstLoss(0.2,
                10))), IDS, new RandomStreams(7));
        int lost = 0;
        int bursts = 0;
        boolean previous = false;
        for (int i = 0; i < 200_000; i++) {
            boolean l = f.lost(0, 2, i);
            lost += l ? 1 : 0;
            bursts += l && !previous ? 1 : 0;
            previous = l;
        }
        assertThat(lost / 2e5).isCloseTo(0.2, within(0.02));
        assertThat((double) lost / bursts).isCloseTo(10, within(1.0));
        // A stranger (the spoofer) is no pair of the fleet: it has no Markov state to lose by.
        assertThat(f.lost(0, Long.MAX_VALUE, 0)).isFalse();
    }

    @Test
    void outagesAndClockJumpsStartAfterTheFirstRiskAndEndWhenTold() {
        FaultSpec.Trigger risk = new FaultSpec.Trigger(true, 2);
        FaultSpec spec = new FaultSpec(0, Optional.empty(), Optional.empty(),
                Optional.of(new FaultSpec.Outage(2, risk, Double.POSITIVE_INFINITY)),
                Optional.of(new FaultSpec.Outage(1, risk, 10)),
                Optional.of(new FaultSpec.ClockJump(1, risk, -5)), Set.of());
        FaultInjector f = new FaultInjector(spec, IDS, new RandomStreams(1));
        long s = 1_000_000_000L;
        assertThat(f.radioDead(1, 100 * s)).as("no risk yet").isFalse();
        assertThat(f.linkUp(1, 100 * s)).isTrue();
        f.observe(50 * s, List.of());  // nobody left NORMAL: still nothing
        assertThat(f.report().firstRiskSeconds()).isNaN();
        f.markFirstRisk(60 * s, 1);
        assertThat(f.radioDead(1, 61 * s)).isFalse();
        assertThat(f.radioDead(1, 62 * s)).isTrue();
        assertThat(f.radioDead(0, 62 * s)).as("UAV 1's radio lives").isFalse();
        assertThat(f.maySend(1, 70 * s)).isFalse();
        assertThat(f.lost(1, 1, 70 * s)).as("a dead radio hears nothing").isTrue();
        assertThat(f.linkUp(1, 62 * s)).isFalse();
        assertThat(f.linkUp(1, 72 * s - 1)).isFalse();
        assertThat(f.linkUp(1, 72 * s)).as("10 s later").isTrue();
        assertThat(f.linkUp(2, 65 * s)).isTrue();
        assertThat(f.clockOffset(0, 61 * s)).isZero();
        assertThat(f.clockOffset(0, 62 * s)).isEqualTo(-5 * s);
        assertThat(f.clockOffset(1, 62 * s)).isZero();
        FaultInjector.Report r = f.report();
        assertThat(r.silencedFrames()).isEqualTo(1);
        assertThat(r.lostRadioDead()).isEqualTo(1);
    }

    private static SimulationResult fly(String faults) throws Exception {
        String json = FACE_TO_FACE + (faults.isEmpty() ? "" : ", \"faults\": " + faults) + "}";
        Scenario s = ScenarioLoader.parse(Path.of("f2f.json"), json);
        return new Simulation(s, RunOptions.quiet()).run();
    }

    @Test
    void aRadioDeadFromTheStartLeavesBothBlindAndTheyCollide() throws Exception {
        SimulationResult healthy = fly("");
        assertThat(healthy.collisionsWithoutLanding(CollisionMonitor.Severity.HARD)).isZero();
        SimulationResult dead = fly("{\"radioDeath\": {\"uav\": 2, \"at\": 0}}");
        assertThat(dead.collisionsWithoutLanding(CollisionMonitor.Severity.HARD)).isPositive();
        assertThat(dead.uavs()).allMatch(u -> u.states().stream()
                .allMatch(x -> x.state() == ProtocolState.NORMAL));
    }

    @Test
    void aSilentPartnerMidEncounterIsLeftByTheGlobalTimeout() throws Exception {
        SimulationResult r = fly("{\"radioDeath\": {\"uav\": 2, \"afterFirstRisk\": 2}}");
        assertThat(r.collisionsWithoutLanding(CollisionMonitor.Severity.HARD)).isZero();
        assertThat(r.allFinished()).isTrue();
        // Fig. 2's global timeout is 120 s: the survivor waits it out, then goes on. Measured
        // on its own states: from leaving NORMAL to coming back to it (what the healthy
        // encounter would have cost is inside that stretch, so the finish is later by less).
        List<StateSpan> states = r.uavs().get(0).states();
        StateSpan firstAway = states.stream().filter(x -> x.state() != ProtocolState.NORMAL)
                .findFirst().orElseThrow();
        double back = states.stream().filter(x -> x.state() == ProtocolState.NORMAL
                && x.from() >= firstAway.from()).mapToDouble(StateSpan::from).min()
                .orElseThrow();
        assertThat(back - firstAway.from()).isBetween(115.0, 130.0);
        double healthy = fly("").uavs().get(0).finishedAt();
        assertThat(r.uavs().get(0).finishedAt() - healthy).isBetween(60.0, 130.0);
    }

    @Test
    void aDroppedFlightControllerLinkDelaysTheEncounterButEndsIt() throws Exception {
        SimulationResult r = fly("{\"linkDrop\": {\"uav\": 1, \"afterFirstRisk\": 0, "
                + "\"duration\": 10}}");
        assertThat(r.collisionsWithoutLanding(CollisionMonitor.Severity.HARD)).isZero();
        assertThat(r.allFinished()).isTrue();
        assertThat(r.uavs().get(0).finishedAt()).isGreaterThan(fly("").uavs().get(0)
                .finishedAt());
    }

    @Test
    void aNonCooperativeUavHasNoProtocolAndIsNotAvoided() throws Exception {
        SimulationResult r = fly("{\"nonCooperative\": [2]}");
        assertThat(r.uavs().get(1).node()).isEmpty();
        assertThat(r.uavs().get(0).node()).isPresent();
        assertThat(r.collisionsWithoutLanding(CollisionMonitor.Severity.HARD)).isPositive();
    }

    @Test
    void theSameFaultsAndSeedGiveTheSameRun() throws Exception {
        String faults = "{\"beaconLoss\": 0.3, \"burstLoss\": {\"meanLoss\": 0.2}, "
                + "\"latency\": {\"extra\": 0.2, \"jitter\": 0.1}}";
        SimulationResult a = fly(faults);
        SimulationResult b = fly(faults);
        assertThat(a.uavs().get(0).finishedAt()).isEqualTo(b.uavs().get(0).finishedAt());
        assertThat(a.minSeparation()).isEqualTo(b.minSeparation());
        assertThat(a.channel()).isEqualTo(b.channel());
    }
}
