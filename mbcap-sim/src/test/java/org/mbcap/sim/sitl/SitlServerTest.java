package org.mbcap.sim.sitl;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.common.CommandAck;
import io.dronefleet.mavlink.common.CommandInt;
import io.dronefleet.mavlink.common.CommandLong;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.HomePosition;
import io.dronefleet.mavlink.common.LocalPositionNed;
import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MavFrame;
import io.dronefleet.mavlink.common.MavMissionResult;
import io.dronefleet.mavlink.common.MavResult;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.MissionRequestInt;
import io.dronefleet.mavlink.common.RequestDataStream;
import io.dronefleet.mavlink.common.SetMode;
import io.dronefleet.mavlink.common.SetPositionTargetLocalNed;
import io.dronefleet.mavlink.common.Statustext;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.util.EnumValue;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.net.InetAddress;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.BooleanSupplier;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.UtmPoint;
import org.mbcap.runtime.Clock;

/**
 * The server against a dronefleet ground station on real loopback TCP: ArduCopter's heartbeat
 * and silence until asked, several clients per port, bad bytes skipped and counted, the
 * mission upload's 1 s re-request and 8 s timeout, GUIDED targets (mavlink-notes §2).
 */
class SitlServerTest {

    private final List<String> log = new CopyOnWriteArrayList<>();
    private SitlServer server;

    private SitlServer start(int count, double speedup) throws IOException {
        server = SitlServer.start(new SitlOptions(count, List.of(HomeLocation.CMAC), 0, speedup,
                InetAddress.getLoopbackAddress(), 0, log::add)
                // The 4.x protocol, ready at once: what this test checks is not the start-up.
                .withFirmware(FirmwareProfile.ARDUCOPTER_4, 0), Clock.system());
        return server;
    }

    @AfterEach
    void stop() {
        if (server != null) {
            server.close();
        }
    }

    @Test
    void heartbeatsAt1HzAndNoTelemetryUntilAStreamIsRequested() throws Exception {
        start(1, 10);
        try (TestGcs gcs = new TestGcs(server.port(0))) {
            Heartbeat hb = gcs.next(Heartbeat.class, 2000);
            assertThat(hb).isNotNull();
            assertThat(hb.type().value()).isEqualTo(2);          // QUADROTOR
            assertThat(hb.autopilot().value()).isEqualTo(3);     // ARDUPILOTMEGA
            assertThat(hb.baseMode().value()).isEqualTo(81);     // STABILIZE disarmed
            assertThat(hb.customMode()).isZero();
            assertThat(hb.systemStatus().value()).isEqualTo(3);  // STANDBY
            // The client's first parse is slow (dronefleet's reflection warms up) and the
            // heartbeats sent meanwhile wait in the socket: let it catch up, then count.
            Thread.sleep(500);
            List<Object> backlog = payloads(gcs.drain());
            assertThat(backlog).allMatch(p -> p instanceof Heartbeat || p instanceof Statustext);
            long t0 = server.clock().nanoTime();
            Thread.sleep(1500);
            List<Object> heard = payloads(gcs.drain());
            long t1 = server.clock().nanoTime();
            long beats = heard.stream().filter(Heartbeat.class::isInstance).count();
            double vehicleSeconds = (t1 - t0) / 1e9;
            // 1 Hz in vehicle time; the two drains may lag the vehicle by different amounts
            // on a loaded host, a tenth of a wall second each, so allow 20 % and 2 beats.
            double slack = 0.2 * vehicleSeconds + 2;
            assertThat((double) beats).isBetween(vehicleSeconds - slack, vehicleSeconds + slack);
            assertThat(heard).allMatch(p -> p instanceof Heartbeat || p instanceof Statustext);

            gcs.send(RequestDataStream.builder().targetSystem(1).targetComponent(1)
                    .reqStreamId(6).reqMessageRate(5).startStop(1).build());   // POSITION
            assertThat(gcs.next(GlobalPositionInt.class, 2000)).isNotNull();
            assertThat(gcs.next(LocalPositionNed.class, 2000)).isNotNull();
            Thread.sleep(500);
            assertThat(payloads(gcs.drain())).noneMatch(p -> p.getClass().getSimpleName()
                    .equals("Attitude"));
        }
    }

    @Test
    void severalClientsShareAPortAndOneLeavingStopsNothing() throws Exception {
        start(1, 10);
        try (TestGcs a = new TestGcs(server.port(0))) {
            TestGcs b = new TestGcs(server.port(0));
            assertThat(a.next(Heartbeat.class, 2000)).isNotNull();
            assertThat(b.next(Heartbeat.class, 2000)).isNotNull();
            waitFor(() -> server.sessions(0).size() == 2);
            b.send(setMode(4));
            // ArduCopter 4.x answers SET_MODE with a heartbeat at once, not a COMMAND_ACK.
            assertThat(b.next(Heartbeat.class, h -> h.customMode() == 4, 2000)).isNotNull();
            b.close();
            waitFor(() -> server.sessions(0).size() == 1);
            // What b did is the vehicle's: a sees GUIDED, and keeps being served.
            assertThat(a.next(Heartbeat.class, h -> h.customMode() == 4, 2000)).isNotNull();
            a.send(command(MavCmd.MAV_CMD_GET_HOME_POSITION));
            assertThat(a.next(HomePosition.class, 2000)).isNotNull();
            assertThat(ack(a, 410)).isEqualTo(MavResult.MAV_RESULT_ACCEPTED);
        }
    }

    @Test
    void garbageTruncatedFramesAndUnknownMessagesAreSkippedAndCounted() throws Exception {
        start(1, 10);
        try (TestGcs gcs = new TestGcs(server.port(0))) {
            assertThat(gcs.next(Heartbeat.class, 2000)).isNotNull();
            byte[] valid = frame(command(MavCmd.MAV_CMD_GET_HOME_POSITION));
            byte[] garbage = new byte[700];
            new Random(5).nextBytes(garbage);
            byte[] truncated = Arrays.copyOf(valid, valid.length - 4);
            byte[] unknownId = valid.clone();
            unknownId[7] = (byte) 0xEE;                  // msgid 0x00EEEE: no such message
            unknownId[8] = (byte) 0xEE;
            gcs.sendRaw(garbage);
            gcs.sendRaw(truncated);
            gcs.sendRaw(unknownId);
            gcs.sendRaw(new byte[] {(byte) 0xFD, 0x09});  // a frame cut after two bytes
            gcs.sendRaw(new byte[64]);
            gcs.sendRaw(valid);
            assertThat(ack(gcs, 410)).isEqualTo(MavResult.MAV_RESULT_ACCEPTED);
            LinkStats stats = server.sessions(0).get(0).stats();
            long junk = garbage.length + truncated.length + unknownId.length + 2 + 64;
            assertThat(stats.skippedBytes()).isEqualTo(junk);
            assertThat(stats.frames()).isGreaterThanOrEqualTo(1);
            assertThat(stats.failed()).isZero();
            assertThat(server.sessions(0).get(0).isClosed()).isFalse();
        }
    }

    @Test
    void anUnansweredUploadIsReRequestedEverySecondAndCancelledAfter8s() throws Exception {
        start(1, 10);
        try (TestGcs gcs = new TestGcs(server.port(0))) {
            gcs.next(Heartbeat.class, 2000);
            long start = server.copter(0).now();            // before the count is read
            gcs.send(MissionCount.builder().targetSystem(1).targetComponent(1).count(3).build());
            List<Object> heard = gcs.until(MissionAck.class, 3000);
            long elapsed = server.copter(0).now() - start;
            assertThat(heard.get(heard.size() - 1)).isInstanceOfSatisfying(MissionAck.class,
                    a -> assertThat(a.type().entry())
                            .isEqualTo(MavMissionResult.MAV_MISSION_OPERATION_CANCELLED));
            assertThat(elapsed / 1e9).isBetween(8.0, 13.0);  // late polls only lengthen it
            assertThat(heard).anyMatch(p -> p instanceof Statustext t
                    && t.text().equals("Mission upload timeout"));
            long requests = heard.stream().filter(p -> p instanceof MissionRequest r
                    && r.seq() == 0).count();
            // At 0 s, then again after each second without an item: 8 in 8 s, one fewer when
            // the busy machine held the vehicle loop up past a re-request.
            assertThat(requests).isBetween(5L, 9L);
            assertThat(heard).noneMatch(MissionRequestInt.class::isInstance);
            assertThat(server.copter(0).missionItems()).hasSize(1);  // home only
        }
    }

    @Test
    void aWrongSeqIsRefusedAndASecondUploaderIsDenied() throws Exception {
        start(1, 10);
        try (TestGcs gcs = new TestGcs(server.port(0)); TestGcs other = new TestGcs(
                server.port(0))) {
            gcs.next(Heartbeat.class, 2000);
            gcs.send(MissionCount.builder().targetSystem(1).targetComponent(1).count(2).build());
            assertThat(gcs.next(MissionRequest.class, 2000).seq()).isZero();
            gcs.send(item(1, 16, 10));
            assertThat(gcs.next(MissionAck.class, 2000).type().entry())
                    .isEqualTo(MavMissionResult.MAV_MISSION_INVALID_SEQUENCE);
            // A count from the other link while the upload runs: DENIED, and it goes on.
            other.send(MissionCount.builder().targetSystem(1).targetComponent(1).count(5)
                    .build());
            MissionAck denied = other.next(MissionAck.class, 2000);
            assertThat(denied).isNotNull();
            gcs.send(item(0, 16, 0));
            assertThat(gcs.next(MissionRequest.class, r -> r.seq() == 1, 2000)).isNotNull();
            gcs.send(item(1, 22, 10));
            assertThat(gcs.next(MissionAck.class, 2000).type().entry())
                    .isEqualTo(MavMissionResult.MAV_MISSION_ACCEPTED);
            assertThat(server.copter(0).missionItems()).hasSize(2);
            assertThat(server.copter(0).missionItems().get(1).command()).isEqualTo(22);
        }
    }

    @Test
    void guidedTakeOffAndALocalPositionTargetMoveTheCopter() throws Exception {
        start(1, 20);
        try (TestGcs gcs = new TestGcs(server.port(0))) {
            gcs.next(Heartbeat.class, 2000);
            gcs.send(command(MavCmd.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 5));
            assertThat(ack(gcs, 22)).isEqualTo(MavResult.MAV_RESULT_FAILED); // not armed
            gcs.send(setMode(4));
            assertThat(gcs.next(Heartbeat.class, h -> h.customMode() == 4, 2000).baseMode()
                    .value()).isEqualTo(89);                     // GUIDED disarmed
            gcs.send(command(MavCmd.MAV_CMD_COMPONENT_ARM_DISARM, 1));
            assertThat(ack(gcs, 400)).isEqualTo(MavResult.MAV_RESULT_ACCEPTED);
            gcs.send(CommandInt.builder().targetSystem(1).targetComponent(1)
                    .command(MavCmd.MAV_CMD_NAV_TAKEOFF).frame(MavFrame.MAV_FRAME_GLOBAL)
                    .z(5).build());
            assertThat(ack(gcs, 22)).isEqualTo(MavResult.MAV_RESULT_DENIED);   // bad frame
            gcs.send(command(MavCmd.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 5));
            assertThat(ack(gcs, 22)).isEqualTo(MavResult.MAV_RESULT_ACCEPTED);
            SitlCopter c = server.copter(0);
            UtmPoint home = c.truePosition();
            waitFor(() -> c.state().relativeAltitude() > 4.5);
            gcs.send(SetPositionTargetLocalNed.builder().targetSystem(1).targetComponent(1)
                    .coordinateFrame(MavFrame.MAV_FRAME_LOCAL_NED).typeMask(EnumValue.create(
                            3576)).x(20).y(0).z(-5).build());
            waitFor(() -> c.state().local().north() > 19.0
                    && c.state().groundSpeed() < 0.2);
            UtmPoint p = c.truePosition();
            assertThat(Math.hypot(p.x() - home.x(), p.y() - home.y())).isBetween(19.0, 21.0);
            assertThat(c.mode()).isEqualTo(FlightMode.GUIDED);
            gcs.send(command(MavCmd.MAV_CMD_COMPONENT_ARM_DISARM, 0));
            assertThat(ack(gcs, 400)).isEqualTo(MavResult.MAV_RESULT_FAILED);  // in the air
            gcs.send(command(MavCmd.MAV_CMD_NAV_LAND));
            assertThat(ack(gcs, 21)).isEqualTo(MavResult.MAV_RESULT_ACCEPTED);
            waitFor(() -> !c.state().armed());
        }
    }

    @Test
    void unknownCommandsAndMessagesGetArduPilotsAnswers() throws Exception {
        start(1, 10);
        try (TestGcs gcs = new TestGcs(server.port(0))) {
            gcs.next(Heartbeat.class, 2000);
            gcs.send(command(MavCmd.MAV_CMD_DO_FLIGHTTERMINATION, 1));
            assertThat(ack(gcs, 185)).isEqualTo(MavResult.MAV_RESULT_UNSUPPORTED);
            gcs.send(command(MavCmd.MAV_CMD_SET_MESSAGE_INTERVAL, 9999, 100000));
            assertThat(ack(gcs, 511)).isEqualTo(MavResult.MAV_RESULT_DENIED);
            gcs.send(command(MavCmd.MAV_CMD_MISSION_START, 1, 0));
            assertThat(ack(gcs, 300)).isEqualTo(MavResult.MAV_RESULT_DENIED);
            gcs.send(command(MavCmd.MAV_CMD_DO_CHANGE_SPEED, 1, -2));
            assertThat(ack(gcs, 178)).isEqualTo(MavResult.MAV_RESULT_DENIED);
            gcs.send(setMode(99));
            // 4.x says why in a STATUSTEXT and sends no COMMAND_ACK for SET_MODE.
            List<Object> heard = gcs.until(Statustext.class, 2000);
            assertThat(heard.get(heard.size() - 1)).isInstanceOfSatisfying(Statustext.class,
                    t -> assertThat(t.text()).isEqualTo("No such mode 99"));
            Thread.sleep(300);
            assertThat(payloads(gcs.drain())).noneMatch(p -> p instanceof CommandAck a
                    && a.command().value() == 11);
            assertThat(server.sessions(0).get(0).stats().failed()).isZero();
        }
    }

    // ---- helpers ----------------------------------------------------------------------------

    private static SetMode setMode(int customMode) {
        return SetMode.builder().targetSystem(1).baseMode(EnumValue.create(1))
                .customMode(customMode).build();
    }

    private static CommandLong command(MavCmd cmd, float... params) {
        float[] p = Arrays.copyOf(params, 7);
        return CommandLong.builder().targetSystem(1).targetComponent(1).command(cmd)
                .param1(p[0]).param2(p[1]).param3(p[2]).param4(p[3]).param5(p[4]).param6(p[5])
                .param7(p[6]).build();
    }

    private static MissionItemInt item(int seq, int command, float altitude) {
        return MissionItemInt.builder().targetSystem(1).targetComponent(1).seq(seq)
                .frame(MavFrame.MAV_FRAME_GLOBAL_RELATIVE_ALT)
                .command(EnumValue.create(MavCmd.class, command)).autocontinue(1)
                .x(-353632610).y(1491652300).z(altitude).build();
    }

    private static MavResult ack(TestGcs gcs, int command) throws InterruptedException {
        CommandAck a = gcs.next(CommandAck.class, c -> c.command().value() == command, 2000);
        assertThat(a).as("COMMAND_ACK for " + command).isNotNull();
        return a.result().entry();
    }

    private static byte[] frame(Object payload) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        MavlinkConnection.create(InputStream.nullInputStream(), out)
                .send2(TestGcs.SYSID, TestGcs.COMPID, payload);
        return out.toByteArray();
    }

    private static List<Object> payloads(List<io.dronefleet.mavlink.MavlinkMessage<?>> ms) {
        List<Object> out = new ArrayList<>();
        ms.forEach(m -> out.add(m.getPayload()));
        return out;
    }

    private static void waitFor(BooleanSupplier condition) throws InterruptedException {
        long end = System.nanoTime() + 10_000_000_000L;
        while (!condition.getAsBoolean() && System.nanoTime() < end) {
            Thread.sleep(10);
        }
        assertThat(condition.getAsBoolean()).as("condition within 10 s").isTrue();
    }
}
