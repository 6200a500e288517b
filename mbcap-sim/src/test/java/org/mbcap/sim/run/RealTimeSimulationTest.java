package org.mbcap.sim.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import org.junit.jupiter.api.Test;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.sim.export.StateSpan;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioLoader;

/**
 * The same encounter on threads and the system clock gives the fast-time outcome: no
 * collision, the same transitions; over the simulated channel and over real UDP broadcast on
 * loopback. The two real-time runs fly side by side: about a minute of wall time.
 */
class RealTimeSimulationTest {

    private static final List<ProtocolState> GAVE_WAY = List.of(ProtocolState.NORMAL,
            ProtocolState.STAND_STILL, ProtocolState.MOVING_ASIDE, ProtocolState.GO_ON_PLEASE,
            ProtocolState.NORMAL);
    private static final List<ProtocolState> OVERTOOK = List.of(ProtocolState.NORMAL,
            ProtocolState.STAND_STILL, ProtocolState.OVERTAKING, ProtocolState.NORMAL);

    private static List<ProtocolState> states(SimUav u) {
        return u.states().stream().map(StateSpan::state).toList();
    }

    @Test
    void aRealTimeRunOnThreadsMatchesTheFastTimeOutcome() throws Exception {
        Scenario s = ScenarioLoader.load(Path.of(
                "src/test/resources/scenarios/realtime-face-to-face.json"));
        SimulationResult fast = new Simulation(s, RunOptions.quiet()).run();
        assertThat(fast.collisions()).isEmpty();
        assertThat(states(fast.uavs().get(0))).isEqualTo(GAVE_WAY);
        assertThat(states(fast.uavs().get(1))).isEqualTo(OVERTOOK);

        CompletableFuture<SimulationResult> channel = CompletableFuture.supplyAsync(() ->
                fly(s, false));
        CompletableFuture<SimulationResult> udp = CompletableFuture.supplyAsync(() ->
                fly(s, true));
        for (SimulationResult real : List.of(channel.get(), udp.get())) {
            assertThat(real.collisions()).isEmpty();
            assertThat(real.minSeparation()).isGreaterThan(7.0);
            assertThat(states(real.uavs().get(0))).isEqualTo(GAVE_WAY);
            assertThat(states(real.uavs().get(1))).isEqualTo(OVERTOOK);
            assertThat(real.channel().received()).isPositive();
            assertThat(real.wallSeconds()).isGreaterThanOrEqualTo(55);  // truly real time
        }
    }

    private static SimulationResult fly(Scenario s, boolean udp) {
        try {
            return new RealTimeSimulation(s, RunOptions.quiet(), udp).run();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
