package org.mbcap.sim.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.beacon.RejectReason;
import org.mbcap.runtime.Listener;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioLoader;

/**
 * The threat of docs/security.md, flown: a stranger 40 m in front of a UAV sends its beacons
 * back as those of the highest id there is. Without required authentication the UAV stops for
 * the phantom and, the phantom never moving off, ends in the deadlock's emergency landing;
 * with it, the UAV ignores every forged beacon (counted) and flies its mission as if alone.
 */
class SpoofingTest {

    private static final String MISSION = "{\"name\": \"spoof\", \"seed\": 3, \"uavs\": [{\"id\": "
            + "1, \"speed\": 10, \"waypoints\": [{\"east\": 0, \"north\": 0}, {\"east\": 1200, "
            + "\"north\": 0}]}], \"faults\": {\"spoofer\": {\"target\": 1, \"ahead\": 40}}";

    private static SimulationResult fly(String auth) throws Exception {
        Scenario s = ScenarioLoader.parse(Path.of("spoof.json"), MISSION + auth + "}");
        return new Simulation(s, RunOptions.quiet()).run();
    }

    private static Listener.Stats heard(SimulationResult r) {
        return r.uavs().get(0).node().orElseThrow().listener().stats();
    }

    @Test
    void withoutAuthenticationTheSpooferGroundsTheUav() throws Exception {
        for (String auth : new String[] {"", ", \"beaconAuth\": {\"required\": false}"}) {
            SimulationResult r = fly(auth);
            SimUav u = r.uavs().get(0);
            assertThat(u.states()).as(auth).anyMatch(x -> x.state()
                    == ProtocolState.STAND_STILL);
            assertThat(u.emergencyLanded()).as(auth).isTrue();
            assertThat(heard(r).stored()).as(auth).isPositive();
        }
    }

    @Test
    void requiredAuthenticationIgnoresTheSpoofer() throws Exception {
        SimulationResult r = fly(", \"beaconAuth\": {\"required\": true}");
        SimUav u = r.uavs().get(0);
        assertThat(u.states()).allMatch(x -> x.state() == ProtocolState.NORMAL);
        assertThat(u.emergencyLanded()).isFalse();
        assertThat(r.allFinished()).isTrue();
        assertThat(heard(r).stored()).isZero();
        assertThat(heard(r).rejected().get(RejectReason.UNSIGNED)).isGreaterThan(100);
    }

    @Test
    void signedAndUnsignedUavsStillAvoidEachOtherWhenNotRequired() throws Exception {
        String f2f = "{\"name\": \"mixed\", \"seed\": 4, \"beaconAuth\": {\"unsigned\": [2]}, "
                + "\"uavs\": [{\"id\": 1, \"speed\": 10, \"waypoints\": [{\"east\": 0, "
                + "\"north\": 0}, {\"east\": 800, \"north\": 0}]}, {\"id\": 2, \"speed\": 10, "
                + "\"waypoints\": [{\"east\": 800, \"north\": 0}, {\"east\": 0, \"north\": 0}]}]}";
        SimulationResult r = new Simulation(ScenarioLoader.parse(Path.of("m.json"), f2f),
                RunOptions.quiet()).run();
        assertThat(r.collisions()).isEmpty();
        assertThat(r.uavs()).allMatch(u -> u.states().stream()
                .anyMatch(x -> x.state() != ProtocolState.NORMAL));
        assertThat(heard(r).rejected().values()).allMatch(n -> n == 0);
    }
}
