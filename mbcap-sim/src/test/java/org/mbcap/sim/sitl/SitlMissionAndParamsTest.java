package org.mbcap.sim.sitl;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.common.CommandAck;
import io.dronefleet.mavlink.common.CommandLong;
import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MavFrame;
import io.dronefleet.mavlink.common.MavMissionResult;
import io.dronefleet.mavlink.common.MavResult;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionClearAll;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionCurrent;
import io.dronefleet.mavlink.common.MissionItem;
import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.common.MissionItemReached;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.MissionRequestList;
import io.dronefleet.mavlink.common.MissionSetCurrent;
import io.dronefleet.mavlink.common.ParamRequestList;
import io.dronefleet.mavlink.common.ParamSet;
import io.dronefleet.mavlink.common.ParamValue;
import io.dronefleet.mavlink.common.SetMode;
import io.dronefleet.mavlink.common.SetPositionTargetGlobalInt;
import io.dronefleet.mavlink.common.Statustext;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.util.EnumValue;
import java.io.IOException;
import java.net.InetAddress;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.BooleanSupplier;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.GeoPoint;
import org.mbcap.runtime.Clock;

/**
 * Missions and parameters through a dronefleet ground station on loopback TCP: MISSION_START
 * from the ground, "Missing Takeoff Cmd", set current, clear, the float download with
 * ArduPilot's warning, the parameter list, a parameter that changes the model, a global
 * GUIDED target (mavlink-notes §2.4-2.7).
 */
class SitlMissionAndParamsTest {

    private static final int LAT = -353632610;
    private static final int LON = 1491652300;
    private final List<String> log = new CopyOnWriteArrayList<>();
    private SitlServer server;

    private void start(double speedup) throws IOException {
        server = SitlServer.start(new SitlOptions(1, List.of(HomeLocation.CMAC), 0, speedup,
                InetAddress.getLoopbackAddress(), 0, log::add)
                // The 4.x protocol, ready at once: what this test checks is not the start-up.
                .withFirmware(FirmwareProfile.ARDUCOPTER_4, 0), Clock.system());
    }

    @AfterEach
    void stop() {
        if (server != null) {
            server.close();
        }
    }

    @Test
    void missionStartOnTheGroundTakesOffAndSetCurrentSkipsAhead() throws Exception {
        start(20);
        try (TestGcs gcs = new TestGcs(server.port(0))) {
            gcs.next(Heartbeat.class, 2000);
            upload(gcs, item(1, 16, 0, 0, 10), item(2, 16, 900, 0, 10));   // no take-off
            gcs.send(SetMode.builder().targetSystem(1).baseMode(EnumValue.create(1))
                    .customMode(4).build());
            gcs.next(Heartbeat.class, h -> h.customMode() == 4, 2000);
            gcs.send(command(MavCmd.MAV_CMD_COMPONENT_ARM_DISARM, 1));
            assertThat(ack(gcs, 400)).isEqualTo(MavResult.MAV_RESULT_ACCEPTED);
            gcs.send(command(MavCmd.MAV_CMD_MISSION_START));
            List<Object> heard = gcs.until(CommandAck.class, 2000);
            assertThat(((CommandAck) heard.get(heard.size() - 1)).result().entry())
                    .isEqualTo(MavResult.MAV_RESULT_FAILED);
            assertThat(heard).anyMatch(p -> p instanceof Statustext t
                    && t.text().equals("Auto: Missing Takeoff Cmd"));

            // Disarmed again (on the ground, armed, it would auto-disarm after DISARM_DELAY).
            gcs.send(command(MavCmd.MAV_CMD_COMPONENT_ARM_DISARM, 0));
            assertThat(ack(gcs, 400)).isEqualTo(MavResult.MAV_RESULT_ACCEPTED);
            upload(gcs, item(1, 22, 0, 0, 8), item(2, 16, 450, 0, 8), item(3, 16, 900, 0, 8),
                    item(4, 21, 0, 0, 0));
            gcs.send(MissionSetCurrent.builder().targetSystem(1).targetComponent(1).seq(3)
                    .build());
            assertThat(gcs.next(MissionCurrent.class, c -> c.seq() == 3, 2000)).isNotNull();
            gcs.send(MissionSetCurrent.builder().targetSystem(1).targetComponent(1).seq(1)
                    .build());
            assertThat(gcs.next(MissionCurrent.class, c -> c.seq() == 1, 2000)).isNotNull();
            gcs.send(command(MavCmd.MAV_CMD_COMPONENT_ARM_DISARM, 1));
            assertThat(ack(gcs, 400)).isEqualTo(MavResult.MAV_RESULT_ACCEPTED);
            gcs.send(command(MavCmd.MAV_CMD_MISSION_START));
            assertThat(ack(gcs, 300)).isEqualTo(MavResult.MAV_RESULT_ACCEPTED);
            assertThat(gcs.next(Heartbeat.class, h -> h.customMode() == 3, 2000)).isNotNull();
            assertThat(gcs.next(MissionItemReached.class, r -> r.seq() == 1, 10_000))
                    .isNotNull();
            // In flight, set current 3: item 2 is skipped, the copter flies to 3 and lands.
            gcs.send(MissionSetCurrent.builder().targetSystem(1).targetComponent(1).seq(3)
                    .build());
            Set<Integer> reached = new HashSet<>();
            long end = System.nanoTime() + 15_000_000_000L;
            while (System.nanoTime() < end && !reached.contains(4)) {
                MissionItemReached r = gcs.next(MissionItemReached.class, 500);
                if (r != null) {
                    reached.add(r.seq());
                }
            }
            assertThat(reached).containsExactlyInAnyOrder(3, 4);
            waitFor(() -> !server.copter(0).state().armed());
        }
    }

    @Test
    void clearAllEmptiesTheMissionAndTheFloatDownloadWarns() throws Exception {
        start(10);
        try (TestGcs gcs = new TestGcs(server.port(0))) {
            gcs.next(Heartbeat.class, 2000);
            upload(gcs, item(1, 22, 0, 0, 12.34f), item(2, 16, 1000, 2000, 20));
            gcs.send(MissionRequest.builder().targetSystem(1).targetComponent(1).seq(2).build());
            List<Object> heard = gcs.until(MissionItem.class, 2000);
            assertThat(heard).anyMatch(p -> p instanceof Statustext t
                    && t.text().equals("got MISSION_REQUEST; use MISSION_REQUEST_INT!"));
            MissionItem wp = (MissionItem) heard.get(heard.size() - 1);
            assertThat(wp.x()).isCloseTo((LAT + 1000) * 1e-7f, org.assertj.core.data.Offset
                    .offset(1e-6f));
            assertThat(wp.z()).isEqualTo(20f);
            gcs.send(MissionRequest.builder().targetSystem(1).targetComponent(1).seq(0).build());
            MissionItem home = gcs.next(MissionItem.class, 2000);
            assertThat(home.z()).isEqualTo(584f);                            // home, MSL

            gcs.send(MissionClearAll.builder().targetSystem(1).targetComponent(1).build());
            assertThat(gcs.next(MissionAck.class, 2000).type().entry())
                    .isEqualTo(MavMissionResult.MAV_MISSION_ACCEPTED);
            gcs.send(MissionRequestList.builder().targetSystem(1).targetComponent(1).build());
            assertThat(gcs.next(MissionCount.class, 2000).count()).isEqualTo(1);  // home only
        }
    }

    @Test
    void theParameterListIsCompleteAndWpnavAccelChangesTheModel() throws Exception {
        start(10);
        try (TestGcs gcs = new TestGcs(server.port(0))) {
            gcs.next(Heartbeat.class, 2000);
            gcs.send(ParamRequestList.builder().targetSystem(1).targetComponent(1).build());
            ParamValue first = gcs.next(ParamValue.class, 2000);
            int count = first.paramCount();
            Set<Integer> indices = new HashSet<>();
            Set<String> names = new HashSet<>();
            indices.add(first.paramIndex());
            names.add(first.paramId());
            while (indices.size() < count) {
                ParamValue v = gcs.next(ParamValue.class, 2000);
                assertThat(v).as("PARAM_VALUE %d of %d", indices.size(), count).isNotNull();
                indices.add(v.paramIndex());
                names.add(v.paramId());
            }
            assertThat(names).contains("WPNAV_SPEED", "WPNAV_ACCEL", "WPNAV_RADIUS",
                    "WPNAV_SPEED_UP", "WPNAV_SPEED_DN", "ANGLE_MAX", "RTL_ALT", "LAND_SPEED",
                    "SYSID_THISMAV", "MIS_TOTAL");

            gcs.send(ParamSet.builder().targetSystem(1).targetComponent(1).paramId("WPNAV_ACCEL")
                    .paramValue(100).build());
            assertThat(gcs.next(ParamValue.class, v -> v.paramId().equals("WPNAV_ACCEL"), 2000)
                    .paramValue()).isEqualTo(100f);
            assertThat(server.copter(0).parameterValue("WPNAV_ACCEL")).isEqualTo(100.0);
            gcs.send(ParamSet.builder().targetSystem(1).targetComponent(1).paramId("NO_SUCH")
                    .paramValue(1).build());
            gcs.send(ParamSet.builder().targetSystem(1).targetComponent(1).paramId("MIS_TOTAL")
                    .paramValue(9).build());                                 // read-only
            assertThat(gcs.next(ParamValue.class, v -> v.paramId().equals("MIS_TOTAL"), 2000)
                    .paramValue()).isEqualTo(1f);
            assertThat(server.sessions(0).get(0).stats().failed()).isZero();
        }
    }

    @Test
    void aGlobalGuidedTargetIsFlownAtTheSetWpnavSpeed() throws Exception {
        start(20);
        try (TestGcs gcs = new TestGcs(server.port(0))) {
            gcs.next(Heartbeat.class, 2000);
            gcs.send(ParamSet.builder().targetSystem(1).targetComponent(1).paramId("WPNAV_SPEED")
                    .paramValue(300).build());
            gcs.next(ParamValue.class, v -> v.paramId().equals("WPNAV_SPEED"), 2000);
            gcs.send(SetMode.builder().targetSystem(1).baseMode(EnumValue.create(1))
                    .customMode(4).build());
            gcs.next(Heartbeat.class, h -> h.customMode() == 4, 2000);
            gcs.send(command(MavCmd.MAV_CMD_COMPONENT_ARM_DISARM, 1));
            ack(gcs, 400);
            gcs.send(command(MavCmd.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 6));
            assertThat(ack(gcs, 22)).isEqualTo(MavResult.MAV_RESULT_ACCEPTED);
            SitlCopter c = server.copter(0);
            waitFor(() -> c.state().relativeAltitude() > 5.5);
            gcs.send(SetPositionTargetGlobalInt.builder().targetSystem(1).targetComponent(1)
                    .coordinateFrame(EnumValue.of(MavFrame.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT))
                    .typeMask(EnumValue.create(3576)).latInt(LAT + 4000).lonInt(LON).alt(6)
                    .build());
            double peak = 0;
            long end = System.nanoTime() + 10_000_000_000L;
            while (System.nanoTime() < end) {
                VehicleState s = c.state();
                peak = Math.max(peak, s.groundSpeed());
                // ArduCopter's position controller creeps the last decimetres at a few cm/s
                // (arducopter-measured.md): wait for arrival, not for the first slow sample.
                if (s.local().north() > 43 && s.groundSpeed() < 0.1 && Math.abs(
                        s.position().latitudeDeg() - (LAT + 4000) * 1e-7) < 1.5e-6) {
                    break;
                }
                Thread.sleep(5);
            }
            GeoPoint at = c.state().position();
            assertThat(at.latitudeDeg()).isCloseTo((LAT + 4000) * 1e-7,
                    org.assertj.core.data.Offset.offset(2e-6));
            // WPNAV_SPEED 3 m/s; the leash controller overshoots it by a few per cent, as
            // ArduCopter 3.5's does (issue 18's copter: 3.08 m/s measured here).
            assertThat(peak).isBetween(2.8, 3.15);
            assertThat(c.mode()).isEqualTo(FlightMode.GUIDED);
        }
    }

    @Test
    void disarmDelayDisarmsAnIdleArmedCopterAndZeroNever() throws Exception {
        start(20);
        try (TestGcs gcs = new TestGcs(server.port(0))) {
            gcs.next(Heartbeat.class, 2000);
            SitlCopter c = server.copter(0);
            // Vehicle time runs 20 times faster than this thread's polls: count from before
            // the ARM, so a late poll can only lengthen the interval, never shorten it.
            long askedAt = c.now();
            gcs.send(command(MavCmd.MAV_CMD_COMPONENT_ARM_DISARM, 1));
            assertThat(ack(gcs, 400)).isEqualTo(MavResult.MAV_RESULT_ACCEPTED);
            waitFor(() -> c.state().armed());            // the next physics step arms it
            waitFor(() -> !c.state().armed());
            assertThat((c.now() - askedAt) / 1e9).isBetween(9.9, 16.0);     // DISARM_DELAY 10

            gcs.send(ParamSet.builder().targetSystem(1).targetComponent(1)
                    .paramId("DISARM_DELAY").paramValue(0).build());
            gcs.next(ParamValue.class, v -> v.paramId().equals("DISARM_DELAY"), 2000);
            gcs.send(command(MavCmd.MAV_CMD_COMPONENT_ARM_DISARM, 1));
            assertThat(ack(gcs, 400)).isEqualTo(MavResult.MAV_RESULT_ACCEPTED);
            long start = c.now();
            while (c.now() - start < 30_000_000_000L) {
                Thread.sleep(20);
            }
            assertThat(c.state().armed()).isTrue();
        }
    }

    // ---- helpers ----------------------------------------------------------------------------

    private static void upload(TestGcs gcs, MissionItemInt... items) throws Exception {
        MissionItemInt home = item(0, 16, 0, 0, 0);
        MissionItemInt[] all = new MissionItemInt[items.length + 1];
        all[0] = home;
        System.arraycopy(items, 0, all, 1, items.length);
        gcs.send(MissionCount.builder().targetSystem(1).targetComponent(1).count(all.length)
                .build());
        for (int i = 0; i < all.length; i++) {
            int seq = i;
            MissionRequest r = gcs.next(MissionRequest.class, q -> q.seq() == seq, 2000);
            assertThat(r).as("MISSION_REQUEST " + seq).isNotNull();
            gcs.send(all[i]);
        }
        assertThat(gcs.next(MissionAck.class, 2000).type().entry())
                .isEqualTo(MavMissionResult.MAV_MISSION_ACCEPTED);
    }

    private static MissionItemInt item(int seq, int command, int dLat, int dLon, float alt) {
        return MissionItemInt.builder().targetSystem(1).targetComponent(1).seq(seq)
                .frame(MavFrame.MAV_FRAME_GLOBAL_RELATIVE_ALT)
                .command(EnumValue.create(MavCmd.class, command)).autocontinue(1)
                .x(command == 22 || command == 21 ? 0 : LAT + dLat)
                .y(command == 22 || command == 21 ? 0 : LON + dLon).z(alt).build();
    }

    private static CommandLong command(MavCmd cmd, float... params) {
        float[] p = Arrays.copyOf(params, 7);
        return CommandLong.builder().targetSystem(1).targetComponent(1).command(cmd)
                .param1(p[0]).param2(p[1]).param3(p[2]).param4(p[3]).param5(p[4]).param6(p[5])
                .param7(p[6]).build();
    }

    private static MavResult ack(TestGcs gcs, int command) throws InterruptedException {
        CommandAck a = gcs.next(CommandAck.class, c -> c.command().value() == command, 2000);
        assertThat(a).as("COMMAND_ACK for " + command).isNotNull();
        return a.result().entry();
    }

    private static void waitFor(BooleanSupplier condition) throws InterruptedException {
        long end = System.nanoTime() + 15_000_000_000L;
        while (!condition.getAsBoolean() && System.nanoTime() < end) {
            Thread.sleep(10);
        }
        assertThat(condition.getAsBoolean()).as("condition within 15 s").isTrue();
    }
}
