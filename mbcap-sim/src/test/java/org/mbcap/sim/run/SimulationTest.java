package org.mbcap.sim.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.log.JsonlEventLog;
import org.mbcap.sim.copter.VehicleProfile;
import org.mbcap.sim.scenario.Protocol;
import org.mbcap.sim.scenario.RandomFleetSpec;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioException;
import org.mbcap.sim.scenario.ScenarioLoader;
import org.mbcap.sim.world.CollisionMonitor;

/** End to end in fast time: the basic encounters of paper §5.2, with and without MBCAP. */
class SimulationTest {

    static Scenario example(String name) throws ScenarioException {
        return ScenarioLoader.load(Path.of("../scenarios/examples/" + name + ".json"));
    }

    static SimulationResult fly(Scenario s) {
        return new Simulation(s, RunOptions.quiet()).run();
    }

    @ParameterizedTest(name = "{0} at 10 m/s")
    @ValueSource(strings = {"face-to-face", "perpendicular", "takeover"})
    void encountersResolveWithoutCollisionAndBothUavsFinish(String name) throws Exception {
        SimulationResult r = fly(example(name));
        assertThat(r.allFinished()).isTrue();
        assertThat(r.collisions()).isEmpty();
        assertThat(r.minSeparation()).isGreaterThan(7.0);
        RunMetrics m = RunMetrics.of(r);
        assertThat(m.fleet().risksDetected()).isEqualTo(2);
        assertThat(m.fleet().deadlocksFailed()).isZero();
        // UAV 1 gives way: it spends time in Go on please; UAV 2 overtakes.
        assertThat(m.uavs().get(0).secondsInState().get(ProtocolState.GO_ON_PLEASE.name()))
                .isPositive();
        assertThat(m.uavs().get(1).secondsInState().get(ProtocolState.OVERTAKING.name()))
                .isGreaterThan(5.0);
        assertThat(m.fleet().beaconMinBytes()).isGreaterThanOrEqualTo(64);
        assertThat(m.fleet().beaconMaxBytes()).isLessThanOrEqualTo(448);
    }

    /**
     * The limit README.md states: one conflict at a time, and no risk check while overtaking
     * (paper §4.2, reference §3), so a third UAV waiting ahead is seen too late. Pinned so a
     * change to it is a decision, not an accident.
     */
    @Test
    void threeUavsMeetingAtOnceCollideButResolvePairByPairWhenStaggered() throws Exception {
        Scenario threeAtOnce = example("three-at-once");
        assertThat(threeAtOnce.vehicle()).isEqualTo(VehicleProfile.ARDUCOPTER_4);
        SimulationResult atOnce = fly(threeAtOnce);
        assertThat(atOnce.collisionsWithoutLanding(CollisionMonitor.Severity.HARD))
                .isGreaterThanOrEqualTo(1);
        assertThat(atOnce.minSeparation()).isLessThan(4.0);
        // 3.5's stop from 10 m/s is half as long (arducopter-measured.md): UAV 3 stops short
        // of UAV 1, with less than the 10 m the protocol's own stops leave.
        SimulationResult shortStop = fly(threeAtOnce.withVehicle(VehicleProfile.ARDUCOPTER_3_5));
        assertThat(shortStop.collisions()).isEmpty();
        assertThat(shortStop.minSeparation()).isBetween(4.0, 10.0);
        SimulationResult staggered = fly(ScenarioLoader.load(
                Path.of("src/test/resources/e2e/face-to-face-and-crossing.json")));
        assertThat(staggered.collisions()).isEmpty();
        assertThat(staggered.allFinished()).isTrue();
    }

    @Test
    void withoutTheProtocolTheFaceToFacePairCollides() throws Exception {
        SimulationResult r = fly(example("face-to-face").withProtocol(Protocol.NONE));
        assertThat(r.collisionsWithoutLanding(CollisionMonitor.Severity.HARD))
                .isGreaterThanOrEqualTo(1);
        assertThat(r.minSeparation()).isLessThan(1.0);
        assertThat(RunMetrics.of(r).fleet().beaconsSent()).isZero();
    }

    @Test
    void mbcapIAlsoResolvesTheFaceToFaceEncounter() throws Exception {
        SimulationResult r = fly(example("face-to-face").withProtocol(Protocol.MBCAP_I));
        assertThat(r.collisions()).isEmpty();
        assertThat(r.allFinished()).isTrue();
        // 50 float points: 640-byte beacons while flying (paper §4.4).
        assertThat(RunMetrics.of(r).fleet().beaconMaxBytes()).isEqualTo(640);
    }

    @Test
    void theSameSeedGivesTheSameRunAndAnotherSeedAnother() throws Exception {
        Scenario s = example("perpendicular");
        Run a = runWithEvents(s);
        Run b = runWithEvents(s);
        Run c = runWithEvents(s.withSeed(2));
        assertThat(a.metrics()).isEqualTo(b.metrics());
        assertThat(a.events()).isEqualTo(b.events());
        assertThat(c.events()).isNotEqualTo(a.events());
    }

    private record Run(RunMetrics metrics, String events) {
    }

    private static Run runWithEvents(Scenario s) throws Exception {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        RunMetrics m;
        Simulation sim;
        try (JsonlEventLog log = new JsonlEventLog(bytes, 0, JsonlEventLog.Flush.BUFFERED)) {
            RunOptions o = new RunOptions(1, true, Optional.of(log), Optional.empty(),
                    () -> false);
            sim = new Simulation(s, o);
            m = RunMetrics.of(sim.run());
        }
        return new Run(m, bytes.toString(StandardCharsets.UTF_8));
    }

    /** The random-fleet example under MBCAP-e with another fleet, seed and time limit. */
    private static Scenario randomFleet(String name, long seed, double limit,
            RandomFleetSpec fleet) throws Exception {
        Scenario s = example("random-fleet-25");
        return new Scenario(s.source(), name, "", seed, Protocol.MBCAP_E, s.paramOverrides(),
                s.origin(), limit, s.physicsStep(), s.channel(), s.wind(), s.gpsError(),
                s.copterParams(), java.util.List.of(), Optional.of(fleet));
    }

    @Test
    void aRandomFleetFliesWithoutProtocolFailures() throws Exception {
        Scenario small = randomFleet("rf-small", 3, 1800,
                new RandomFleetSpec(12, 2000, 100, 250, 500, 0.75, 12, 30, 10));
        SimulationResult r = fly(small);
        assertThat(r.uavs()).hasSize(12);
        assertThat(r.allFinished()).isTrue();
        assertThat(RunMetrics.of(r).fleet().deadlocksFailed()).isZero();
        assertThat(r.channel().sent()).isPositive();
    }
}
