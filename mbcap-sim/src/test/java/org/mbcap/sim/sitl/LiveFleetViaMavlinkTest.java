package org.mbcap.sim.sitl;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.DatagramSocket;
import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.sim.export.StateSpan;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.run.RunOptions;
import org.mbcap.sim.run.SimulationResult;
import org.mbcap.sim.run.ViaMavlinkOptions;
import org.mbcap.sim.run.ViaMavlinkSimulation;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioLoader;
import org.mbcap.uav.mavlink.gcs.GcsEndpoint;
import org.mbcap.uav.mavlink.gcs.LiveFleet;

/**
 * Issue 22, the fleet live in a ground station: a {@code run --via-mavlink} of three UAVs (1
 * and 2 face to face, 3 on a parallel leg 150 m north) with {@code --gcs} and {@code --tlog},
 * pymavlink listening on the one UDP port as QGroundControl or MAVProxy would
 * (src/test/resources/sitl/gcs_listen.py). It must see every UAV under its own system id
 * (HEARTBEAT and GLOBAL_POSITION_INT), each UAV's neighbours as ADSB_VEHICLE where they truly
 * were, the protocol's state changes as STATUSTEXT in the order the UAVs passed them, and its
 * parameter read answered; and pymavlink's mavlogdump.py reads each UAV's .tlog. In-process
 * arducopter-4 copters, ready at once, at 3x: about 25 s on a loaded machine.
 */
class LiveFleetViaMavlinkTest {

    private static final double SPEEDUP = 3;

    private static final String SCENARIO = """
            {"name": "live-three", "seed": 1, "protocol": "mbcap-e", "altitude": 20,
             "timeLimit": 300, "uavs": [
              {"id": 1, "speed": 10, "waypoints": [{"east": -100, "north": 0},
                                                   {"east": 100, "north": 0}]},
              {"id": 2, "speed": 10, "waypoints": [{"east": 100, "north": 0},
                                                   {"east": -100, "north": 0}]},
              {"id": 3, "speed": 10, "waypoints": [{"east": -80, "north": 150},
                                                   {"east": 80, "north": 150}]}]}
            """;

    @Test
    void oneGroundStationSeesTheFleetItsTrafficAndItsStates(@TempDir Path dir)
            throws Exception {
        Scenario s = ScenarioLoader.parse(dir.resolve("live-three.json"), SCENARIO);
        int port;
        try (DatagramSocket probe = new DatagramSocket(new InetSocketAddress("127.0.0.1", 0))) {
            port = probe.getLocalPort();
        }
        PymavlinkPeer.python();  // the venv first, outside the listener's time
        CompletableFuture<PymavlinkPeer.Outcome> gcs = CompletableFuture.supplyAsync(() -> {
            try {
                return PymavlinkPeer.script("gcs_listen.py", 120, Integer.toString(port), "100",
                        "2");
            } catch (Exception e) {
                throw new IllegalStateException(e);
            }
        });
        Thread.sleep(1500);  // python and pymavlink start; what it misses meanwhile is boot
        List<String> log = Collections.synchronizedList(new ArrayList<>());
        Path tlogs = dir.resolve("tlogs");
        SimulationResult r;
        try (LiveFleet live = LiveFleet.open(new LiveFleet.Settings(List.of(GcsEndpoint.parse(
                "udp:127.0.0.1:" + port)), Optional.of(tlogs), ""), log::add)) {
            ViaMavlinkOptions via = new ViaMavlinkOptions(SPEEDUP, 0, Optional.empty(),
                    Optional.empty(), dir, log::add).withFirmware(FirmwareProfile.ARDUCOPTER_4,
                    0);
            r = new ViaMavlinkSimulation(s, RunOptions.quiet(), false, via).showTo(live).run();
            assertThat(live.relayedRequests()).as("parameter reads relayed")
                    .isGreaterThanOrEqualTo(3);
        }
        PymavlinkPeer.Outcome o = gcs.get(60, TimeUnit.SECONDS);
        assertThat(o.exitCode()).as(o.output()).isZero();
        assertThat(r.allFinished()).as("%s", log).isTrue();
        assertThat(r.collisions()).isEmpty();

        GroundStationLog gs = new GroundStationLog(o.output());
        List<GroundStationLog.Line> lines = gs.lines;
        // Every UAV under its own system id, as an ArduPilot quadrotor.
        for (int id = 1; id <= 3; id++) {
            int sys = id;
            assertThat(lines).as("HEARTBEAT of system %d", sys).anyMatch(l -> l.kind().equals(
                    "HB") && l.sysid() == sys && l.compid() == 1 && l.rest()[0].equals("2"));
            assertThat(lines.stream().filter(l -> l.kind().equals("POS") && l.sysid() == sys)
                    .count()).as("GLOBAL_POSITION_INT of system %d", sys).isGreaterThan(50);
            assertThat(lines).as("WPNAV_SPEED read from system %d", sys).anyMatch(l -> l.kind()
                    .equals("PARAM") && l.sysid() == sys && l.rest()[0].equals("WPNAV_SPEED"));
        }

        // ADSB_VEHICLE: each UAV's neighbours, from its companion (191), called UAVn, where
        // they truly were (their own positions) within 0.7 s of vehicle time before the report
        // (a position sample is up to 250 ms old when a beacon is built, beacons go every
        // 200 ms, the ground station is told within 200 ms), and 50 ms of wall for the stamps
        // of a python process on a busy machine.
        assertThat(lines).filteredOn(l -> l.kind().equals("ADSB")).isNotEmpty()
                .allMatch(l -> l.compid() == 191 && (int) l.d(0) != l.sysid()
                        && l.rest()[7].equals("UAV" + (int) l.d(0)));
        GroundStationLog.Errors e = gs.adsbErrors(0.7 / SPEEDUP + 0.05);
        System.out.println("ADSB_VEHICLE vs true positions: " + e);
        for (int a = 1; a <= 3; a++) {
            for (int b = 1; b <= 3; b++) {
                if (a != b) {
                    assertThat(e.pairs()[a][b]).as("ADSB_VEHICLE of UAV %d from UAV %d", b, a)
                            .isGreaterThan(20);
                }
            }
        }
        assertThat(e.reports()).isGreaterThan(50);
        assertThat(e.p95()).as("95 %% of the reports within [m]").isLessThan(3.0);
        assertThat(e.max()).as("every report within [m]").isLessThan(6.0);

        // STATUSTEXT: the state changes, in the order each UAV passed them.
        for (int id = 1; id <= 2; id++) {
            int sys = id;
            List<String> texts = gs.mbcapTexts(sys);
            System.out.println("UAV " + id + " texts: " + texts);
            // MAV_SEVERITY_WARNING (4) for the risk, as ArduPilot warns.
            assertThat(lines).anyMatch(l -> l.kind().equals("TEXT") && l.sysid() == sys
                    && l.rest()[0].equals("4") && l.rest()[1].startsWith("MBCAP: stand still"));
            List<ProtocolState> passed = states(r.uavs().get(id - 1));
            assertThat(texts).hasSize(passed.size() - 1);
            for (int i = 0; i < texts.size(); i++) {
                assertThat(texts.get(i)).startsWith(GroundStationLog.prefix(passed.get(i + 1)));
            }
            assertThat(texts.get(0)).isEqualTo("MBCAP: stand still, risk with UAV " + (3 - id));
        }
        assertThat(gs.mbcapTexts(3)).isEmpty();

        // A .tlog per UAV, read back by mavlogdump.py: the link both ways and MBCAP's own.
        for (int id : new int[] {1, 3}) {
            assertThat(tlogs.resolve("uav-2.tlog")).isRegularFile();
            Path tlog = tlogs.resolve("uav-" + id + ".tlog");
            assertThat(tlog).isRegularFile();
            PymavlinkPeer.Outcome dump = PymavlinkPeer.tool("mavlogdump.py", 60, "--types",
                    "HEARTBEAT,MISSION_ITEM_INT,ADSB_VEHICLE,STATUSTEXT", tlog.toString());
            assertThat(dump.exitCode()).as(dump.output()).isZero();
            List<String> d = dump.output().lines().toList();
            assertThat(d).as("uav-%d.tlog", id).anyMatch(l -> l.contains("HEARTBEAT {"))
                    .anyMatch(l -> l.contains("MISSION_ITEM_INT {"))
                    .anyMatch(l -> l.contains("ADSB_VEHICLE {"));
            if (id < 3) {
                String first = "MBCAP: stand still, risk with UAV " + (3 - id);
                assertThat(d).anyMatch(l -> l.contains("STATUSTEXT {") && l.contains(first));
            }
            System.out.println("uav-" + id + ".tlog: " + Files.size(tlog) + " bytes, "
                    + d.size() + " messages of the 4 types");
        }
    }

    private static List<ProtocolState> states(SimUav u) {
        List<ProtocolState> out = new ArrayList<>();
        for (StateSpan s : u.states()) {
            if (out.isEmpty() || out.get(out.size() - 1) != s.state()) {
                out.add(s.state());
            }
        }
        return out;
    }
}
