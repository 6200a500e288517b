package org.mbcap.sim.run;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.sim.export.StateSpan;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioLoader;

/**
 * Issue 5 §4: paper scenario 3 (face to face at 10 m/s) flown via MAVLink, each node driving a
 * MavlinkCopter over TCP to an in-process SITL copter, gives the fast-time run's protocol
 * outcome: no collision, both missions finished, UAV 1 (the lower id) moves aside and UAV 2
 * overtakes, through the same states in the same order. At 6x speedup: about 40 s of wall time.
 */
class ViaMavlinkTest {

    private static final double SPEEDUP = 6;

    /** The distinct states a UAV passed through, in order. */
    private static List<ProtocolState> states(SimUav u) {
        List<ProtocolState> out = new ArrayList<>();
        for (StateSpan s : u.states()) {
            if (out.isEmpty() || out.get(out.size() - 1) != s.state()) {
                out.add(s.state());
            }
        }
        return out;
    }

    @Test
    void scenarioThreeViaMavlinkHasTheFastTimeOutcome(@TempDir Path dir) throws Exception {
        Scenario s = ScenarioLoader.load(Path.of("../scenarios/paper/s3-face-to-face.json"));
        SimulationResult fast = new Simulation(s, RunOptions.quiet()).run();
        List<String> log = Collections.synchronizedList(new ArrayList<>());
        ViaMavlinkSimulation via = new ViaMavlinkSimulation(s, RunOptions.quiet(), false,
                new ViaMavlinkOptions(SPEEDUP, 0, Optional.empty(), Optional.empty(), dir,
                        log::add));
        SimulationResult real = via.run();

        for (SimulationResult r : List.of(fast, real)) {
            assertThat(r.collisions()).isEmpty();
            assertThat(r.minSeparation()).isGreaterThan(5.0);
            assertThat(r.allFinished()).isTrue();
            assertThat(r.interrupted()).isFalse();
        }
        for (int i = 0; i < 2; i++) {
            SimUav f = fast.uavs().get(i);
            SimUav v = real.uavs().get(i);
            assertThat(v.id()).isEqualTo(f.id());
            assertThat(states(v)).as("UAV %d's states", v.id()).isEqualTo(states(f));
            double flown = f.finishedAt() - f.takeoffAt();
            assertThat(v.finishedAt() - v.takeoffAt()).as("UAV %d's flight time", v.id())
                    .isCloseTo(flown, within(0.1 * flown));
            // The SITL copter truly flew the 1244 m mission and the detour, as far as the
            // fast-time copter did.
            assertThat(v.pathLength()).isGreaterThan(1244)
                    .isCloseTo(f.pathLength(), within(0.05 * f.pathLength()));
            assertThat(v.track()).hasSizeGreaterThan(100);
        }
        // The low-priority UAV (id 1) is the one that yields, in both runs.
        for (SimulationResult r : List.of(fast, real)) {
            assertThat(states(r.uavs().get(0))).containsExactly(ProtocolState.NORMAL,
                    ProtocolState.STAND_STILL, ProtocolState.MOVING_ASIDE,
                    ProtocolState.GO_ON_PLEASE, ProtocolState.NORMAL);
            assertThat(states(r.uavs().get(1))).containsExactly(ProtocolState.NORMAL,
                    ProtocolState.STAND_STILL, ProtocolState.OVERTAKING, ProtocolState.NORMAL);
        }
        // Vehicle time ran 6x the wall: the clocks were scaled, not skipped.
        assertThat(real.realTimeFactor()).isCloseTo(SPEEDUP, within(0.5));
        assertThat(real.channel().received()).isPositive();
        // Everything went over MAVLink: missions uploaded, links up, landed via the driver.
        assertThat(log).anyMatch(l -> l.startsWith("UAV 1: mission uploaded: 4 items"))
                .anyMatch(l -> l.startsWith("UAV 2: mission uploaded: 4 items"))
                .anyMatch(l -> l.equals("UAV 1: landed and disarmed"))
                .anyMatch(l -> l.equals("UAV 2: landed and disarmed"));
        assertThat(via.linkReports()).hasSize(2).allMatch(l -> !l.contains("failed"));
    }
}
