package org.mbcap.sim.run;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.log.JsonlEventLog;
import org.mbcap.sim.export.StateSpan;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioLoader;

/**
 * Issue 5 §4: paper scenario 3 (face to face at 10 m/s) flown via MAVLink, each node driving a
 * MavlinkCopter over TCP to an in-process SITL copter, gives the fast-time run's protocol
 * outcome: no collision, both missions finished, UAV 1 (the lower id) moves aside and UAV 2
 * overtakes, through the same states in the same order.
 *
 * <p>Issue 17: the copters start up as ArduCopter 3.5.7 does, the full default start-up
 * (MAVLink1, a 3.2 s silence, home at 18.5 s, arming refused until about 41 s): both UAVs
 * wait for their autopilots, hear their PreArm texts, report no link loss at boot, take off
 * after the EKF has a position, and still resolve the encounter as in fast time; every
 * autopilot's STATUSTEXT is in events.jsonl. At 6x: about 45 s of wall time.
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
        Path eventsFile = dir.resolve("events.jsonl");
        SimulationResult real;
        ViaMavlinkSimulation via;
        try (JsonlEventLog events = JsonlEventLog.create(eventsFile, 0,
                JsonlEventLog.Flush.BUFFERED)) {
            RunOptions options = new RunOptions(1, false, Optional.of(events),
                    Optional.empty(), () -> false);
            // The defaults: arducopter-3.5 and its full measured start-up.
            via = new ViaMavlinkSimulation(s, options, false, new ViaMavlinkOptions(SPEEDUP, 0,
                    Optional.empty(), Optional.empty(), dir, log::add));
            real = via.run();
        }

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
        assertThat(via.linkReports()).hasSize(2).allMatch(l -> !l.contains("failed"))
                .allMatch(l -> l.contains(" 0 link losses"));
        assertThat(real.failures()).isEmpty();
        assertThat(real.pace()).hasValueSatisfying(p -> {
            assertThat(p.achieved()).isCloseTo(SPEEDUP, within(0.3));
            assertThat(p.lagging()).isFalse();
        });

        // The start-up, as events.jsonl tells it for each UAV.
        ObjectMapper json = new ObjectMapper();
        List<JsonNode> lines = new ArrayList<>();
        for (String line : Files.readAllLines(eventsFile)) {
            lines.add(json.readTree(line));
        }
        for (long id : new long[] {1, 2}) {
            List<JsonNode> mine = lines.stream().filter(e -> e.get("uav").asLong() == id)
                    .toList();
            List<String> texts = mine.stream().filter(e -> e.get("event").asText()
                    .equals("statustext")).map(e -> e.get("text").asText()).toList();
            assertThat(texts).as("UAV %d's autopilot texts", id).contains(
                    "APM:Copter V3.5.7 (b11c6af3)", "EKF2 IMU0 Origin set to GPS",
                    "EKF2 IMU0 is using GPS").anyMatch(t -> t.startsWith("PreArm: "));
            assertThat(mine).as("no link loss at boot").noneMatch(e -> e.get("event").asText()
                    .equals("link_lost"));
            double usingGps = mine.stream().filter(e -> e.get("event").asText()
                    .equals("statustext") && e.get("text").asText().equals(
                    "EKF2 IMU0 is using GPS")).findFirst().orElseThrow().get("t").asDouble();
            double takeoff = mine.stream().filter(e -> e.get("event").asText()
                    .equals("takeoff")).findFirst().orElseThrow().get("t").asDouble();
            // The release waits for the EKF's absolute position (40.5 s after the connect).
            assertThat(takeoff).isGreaterThan(usingGps);
        }
        assertThat(log).anyMatch(l -> l.matches("UAV \\d: waiting for the autopilot: "
                + "PreArm: .* \\(\\d+ s\\)"));
    }
}
