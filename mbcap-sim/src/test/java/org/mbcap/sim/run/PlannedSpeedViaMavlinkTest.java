package org.mbcap.sim.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.sim.export.TrackPoint;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioLoader;
import org.mbcap.sim.sitl.FirmwareProfile;

/**
 * Issue 17 §6: the planned speed is really applied. ArduCopter 4.x refuses DO_CHANGE_SPEED
 * before GUIDED (in STABILIZE) and starts AUTO at WPNAV_SPEED (10 m/s) again; a copter told
 * 5 m/s before its take-off flew 10 m/s while its beacons predicted 5. Over MAVLink to the
 * arducopter-4 copter the UAV must cruise at its 5 m/s. Ready at once, at 10x: about 8 s.
 */
class PlannedSpeedViaMavlinkTest {

    private static final String SCENARIO = """
            {"name": "one-leg", "seed": 1, "protocol": "mbcap-e", "altitude": 10,
             "timeLimit": 200, "uavs": [
              {"id": 1, "speed": 5, "waypoints": [{"east": 0, "north": 0},
                                                  {"east": 150, "north": 0}]}]}
            """;

    @Test
    void anArduCopter4FliesThePlannedSpeedNotItsWpnavSpeed(@TempDir Path dir) throws Exception {
        Scenario s = ScenarioLoader.parse(dir.resolve("one-leg.json"), SCENARIO);
        List<String> log = Collections.synchronizedList(new ArrayList<>());
        ViaMavlinkOptions via = new ViaMavlinkOptions(10, 0, Optional.empty(), Optional.empty(),
                dir, log::add).withFirmware(FirmwareProfile.ARDUCOPTER_4, 0);
        SimulationResult r = new ViaMavlinkSimulation(s, RunOptions.quiet(), false, via).run();

        assertThat(r.allFinished()).as("%s", log).isTrue();
        SimUav u = r.uavs().get(0);
        double fastest = u.track().stream().mapToDouble(TrackPoint::speed).max().orElse(0);
        assertThat(fastest).as("cruise speed [m/s]").isBetween(4.5, 5.5);
        // 150 m at 5 m/s takes about 30 s (at 10 m/s, 15 s).
        long cruising = u.track().stream().filter(p -> p.speed() > 4).count();
        double seconds = cruising * (u.track().get(1).t() - u.track().get(0).t());
        assertThat(seconds).isGreaterThan(25);
    }
}
