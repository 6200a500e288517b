package org.mbcap.uav.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Path;
import org.assertj.core.data.Offset;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.runtime.Clock;
import org.mbcap.uav.peer.ScriptedVehicle;

/**
 * MavlinkCopter against pymavlink acting as ArduCopter ({@link ScriptedVehicle}): real MAVLink
 * bytes from an implementation nobody here wrote, over loopback TCP, UDP both ways, and a
 * serial line through a socat pty pair.
 */
class PymavlinkVehicleTest {

    private static final GeoPoint HOME = new GeoPoint(39.482, -0.346, 20.0);
    private static final String HOME_ARG = "39.482,-0.346,20.0";

    private ScriptedVehicle vehicle;
    private MavlinkCopter copter;
    private ScriptedVehicle.PtyPair pty;
    private final List<CopterEvent> events = new CopyOnWriteArrayList<>();

    @AfterEach
    void stop() {
        if (copter != null) {
            copter.close();
        }
        if (vehicle != null) {
            vehicle.close();
        }
        if (pty != null) {
            pty.close();
        }
    }

    private void connect(String fc) throws Exception {
        copter = new MavlinkCopter(LinkSpecParser.parse(fc), MavlinkCopterConfig.DEFAULTS,
                Clock.system());
        copter.addEventListener(events::add);
        copter.start();
        assertThat(TestVehicle.await(15, () -> copter.linkUp() && copter.home().isPresent()
                && copter.gpsFix() && copter.telemetry().isPresent()))
                .as("link, home, fix and telemetry from pymavlink; its stderr: %s",
                        vehicle.stderr()).isTrue();
    }

    @Test
    void overTcpTheStreamsAreAskedForTheMissionGoesUpWithMissionRequestAndComesBackSame()
            throws Exception {
        int port = ScriptedVehicle.freeTcpPort();
        vehicle = ScriptedVehicle.start("tcpin:127.0.0.1:" + port, HOME_ARG);
        connect("tcp:127.0.0.1:" + port);

        // pymavlink saw our GCS heartbeat (type 6 = MAV_TYPE_GCS) and our stream requests.
        assertThat(vehicle.awaitEvent("gcs_heartbeat 255 6", 3)).isPresent();
        assertThat(vehicle.events("interval 33 250000")).hasSize(1);
        assertThat(vehicle.events("data_stream 6 4 1")).hasSize(1);
        Telemetry t = copter.telemetry().orElseThrow();
        UtmPoint home = copter.projection().orElseThrow().toUtm(HOME);
        assertThat(t.position().x()).isCloseTo(home.x(), Offset.offset(0.5));
        assertThat(t.position().y()).isCloseTo(home.y(), Offset.offset(0.5));
        assertThat(t.position().z()).isCloseTo(0, Offset.offset(0.01));  // above home

        // ArduCopter asks with MISSION_REQUEST; the vehicle drops item 2 once and asks again.
        vehicle.send("drop 2");
        List<MavMissionItem> items = MissionItems.forUpload(MavlinkCopterTest.mission(), HOME);
        UploadReport report = copter.uploadMission(items).get(20, TimeUnit.SECONDS);
        assertThat(report.items()).isEqualTo(4);
        assertThat(report.plainRequests()).isEqualTo(5);  // 4 items + the re-request
        assertThat(report.intRequests()).isZero();
        String uploaded = vehicle.awaitEvent("uploaded", 3).orElseThrow();
        assertThat(uploaded).startsWith("uploaded 4 plain_requests 5 int_requests 0 "
                + "rerequests 1 ");
        assertThat(vehicle.events("float_item")).isEmpty();
        JsonNode held = new ObjectMapper().readTree(uploaded.substring(uploaded.indexOf('[')));
        for (MavMissionItem i : items) {
            JsonNode h = held.get(i.seq());
            assertThat(h.get("command").asInt()).as("item %d", i.seq()).isEqualTo(i.command());
            assertThat(h.get("frame").asInt()).isEqualTo(i.frame());
            assertThat(h.get("x").asInt()).isEqualTo(i.x());
            assertThat(h.get("y").asInt()).isEqualTo(i.y());
            assertThat((float) h.get("z").asDouble()).isEqualTo(i.z());
        }
        List<MavMissionItem> back = copter.downloadMission().get(20, TimeUnit.SECONDS);
        assertThat(MissionItems.difference(items, back)).isEmpty();

        // A mode change counts only once the heartbeat shows it.
        assertThat(copter.changeMode(FlightMode.GUIDED).get(10, TimeUnit.SECONDS))
                .isEqualTo(FlightMode.GUIDED);
        assertThat(vehicle.events("mode GUIDED")).isNotEmpty();
        assertThat(copter.mode()).isEqualTo(FlightMode.GUIDED);

        // MISSION_ITEM_REACHED and MISSION_CURRENT are tracked.
        vehicle.send("reach 2");
        assertThat(TestVehicle.await(5, () -> copter.lastReachedSeq() == 2
                && copter.missionCurrent() == 3)).isTrue();
        assertThat(events).anyMatch(e -> e instanceof CopterEvent.ItemReached r
                && r.seq() == 2);

        // Garbage between pymavlink's frames is skipped and counted; the link stays up.
        long skippedBefore = copter.stats().link().bytesSkipped();
        vehicle.send("garbage 300");
        assertThat(vehicle.awaitEvent("garbage", 3)).isPresent();
        long heartbeats = copter.stats().heartbeats();
        assertThat(TestVehicle.await(5, () -> copter.stats().heartbeats() >= heartbeats + 2))
                .isTrue();
        assertThat(copter.stats().link().bytesSkipped() - skippedBefore)
                .isGreaterThanOrEqualTo(250);
        assertThat(copter.linkUp()).isTrue();
        assertThat(copter.stats().linkLosses()).isZero();
    }

    @Test
    void overUdpToAListeningVehicle() throws Exception {
        int port = ScriptedVehicle.freeUdpPort();
        vehicle = ScriptedVehicle.start("udpin:127.0.0.1:" + port, HOME_ARG);
        connect("udp:127.0.0.1:" + port);
        List<MavMissionItem> items = MissionItems.forUpload(MavlinkCopterTest.mission(), HOME);
        UploadReport report = copter.uploadMission(items).get(20, TimeUnit.SECONDS);
        assertThat(report.plainRequests()).isEqualTo(4);
        assertThat(vehicle.awaitEvent("uploaded 4 plain_requests 4", 3)).isPresent();
        assertThat(copter.changeMode(FlightMode.LOITER).get(10, TimeUnit.SECONDS))
                .isEqualTo(FlightMode.LOITER);
    }

    @Test
    void overUdpInFromAVehicleThatSendsToUs() throws Exception {
        int port = ScriptedVehicle.freeUdpPort();
        vehicle = ScriptedVehicle.start("udpout:127.0.0.1:" + port, HOME_ARG);
        connect("udpin:" + port);
        assertThat(vehicle.awaitEvent("interval 33 250000", 3)).isPresent();
        List<MavMissionItem> items = MissionItems.forUpload(MavlinkCopterTest.mission(), HOME);
        assertThat(copter.uploadMission(items).get(20, TimeUnit.SECONDS).items()).isEqualTo(4);
    }

    @Test
    void overASerialLineThroughASocatPtyPair(@TempDir Path dir) throws Exception {
        pty = ScriptedVehicle.PtyPair.open(dir);
        vehicle = ScriptedVehicle.start(pty.vehicleEnd().toString(), HOME_ARG);
        connect("serial:" + pty.javaEnd() + ":57600");
        assertThat(copter.stats().link().connects()).isEqualTo(1);
        List<MavMissionItem> items = MissionItems.forUpload(MavlinkCopterTest.mission(), HOME);
        UploadReport report = copter.uploadMission(items).get(20, TimeUnit.SECONDS);
        assertThat(report.plainRequests()).isEqualTo(4);
        assertThat(vehicle.awaitEvent("uploaded 4 plain_requests 4", 3)).isPresent();
        assertThat(MissionItems.difference(items,
                copter.downloadMission().get(20, TimeUnit.SECONDS))).isEmpty();
        assertThat(copter.changeMode(FlightMode.GUIDED).get(10, TimeUnit.SECONDS))
                .isEqualTo(FlightMode.GUIDED);
    }

    @Test
    void aSerialLineThatGoesAwayIsReopenedWhenItComesBack(@TempDir Path dir) throws Exception {
        pty = ScriptedVehicle.PtyPair.open(dir);
        vehicle = ScriptedVehicle.start(pty.vehicleEnd().toString(), HOME_ARG);
        connect("serial:" + pty.javaEnd() + ":57600");

        // The cable is pulled: socat (both ptys) and the vehicle's side go away.
        pty.close();
        vehicle.close();
        assertThat(TestVehicle.await(6, () -> !copter.linkUp())).isTrue();
        // The flag drops first; listeners hear of it just after, on the link's thread.
        assertThat(TestVehicle.await(1, () -> events.stream().anyMatch(e ->
                e instanceof CopterEvent.LinkChanged l && !l.up()))).isTrue();
        assertThat(TestVehicle.await(6, () -> copter.lastLinkError().contains(
                "no such serial device"))).as(copter.lastLinkError()).isTrue();

        // Plugged in again: a new pty pair under the same names, the vehicle on it.
        pty = ScriptedVehicle.PtyPair.open(dir);
        vehicle = ScriptedVehicle.start(pty.vehicleEnd().toString(), HOME_ARG);
        assertThat(TestVehicle.await(10, copter::linkUp)).as(copter.lastLinkError()).isTrue();
        assertThat(copter.stats().link().connects()).isGreaterThanOrEqualTo(2);
        assertThat(vehicle.awaitEvent("interval 33 250000", 5)).as("streams asked again")
                .isPresent();
    }

    @Test
    void aVehicleSilentForMoreThanThreeSecondsIsReportedLostThenRecovers() throws Exception {
        int port = ScriptedVehicle.freeTcpPort();
        vehicle = ScriptedVehicle.start("tcpin:127.0.0.1:" + port, HOME_ARG);
        connect("tcp:127.0.0.1:" + port);
        // The 3 s count once the link is steady (five heartbeats in a row); before, a boot
        // gap is given 5 s (AutopilotStartupTest).
        assertThat(TestVehicle.await(8, copter::linkSteady)).isTrue();
        // The silence starts between sentAt and silentAt (the peer's line reaches us late on
        // a loaded host): lower bounds count from the first, upper bounds from the second.
        long sentAt = System.nanoTime();
        vehicle.send("silent 5");
        assertThat(vehicle.awaitEvent("silent", 3)).isPresent();
        long silentAt = System.nanoTime();

        assertThat(TestVehicle.await(6, () -> !copter.linkUp())).isTrue();
        long lostAt = System.nanoTime();
        // The last heartbeat came up to 1 s before the silence; lost 3 s after it.
        assertThat((lostAt - sentAt) / 1e9).isGreaterThan(1.9);
        assertThat((lostAt - silentAt) / 1e9).isLessThan(4.3);
        TestVehicle.await(1, () -> events.stream().anyMatch(e ->
                e instanceof CopterEvent.LinkChanged l && !l.up()));
        assertThat(events).anyMatch(e -> e instanceof CopterEvent.LinkChanged l && !l.up()
                && l.reason().startsWith("no heartbeat for 3."));
        // While the link is lost the protocol's commands are refused, not queued.
        assertThat(copter.brake()).isFalse();
        assertThat(copter.goTo(new UtmPoint(0, 0, 10))).isFalse();
        assertThat(copter.resumeMission()).isFalse();

        long samplesBefore = copter.telemetry().orElseThrow().timeNanos();
        assertThat(TestVehicle.await(6, copter::linkUp)).as("recovered").isTrue();
        assertThat((System.nanoTime() - sentAt) / 1e9).isGreaterThan(4.9);
        assertThat(events).anyMatch(e -> e instanceof CopterEvent.LinkChanged l && l.up()
                && l.timeNanos() > lostAt);
        assertThat(TestVehicle.await(5, () -> copter.telemetry().orElseThrow().timeNanos()
                > samplesBefore)).as("telemetry again").isTrue();
        assertThat(copter.stats().linkLosses()).isEqualTo(1);
        assertThat(copter.brake()).isTrue();
        assertThat(vehicle.awaitEvent("mode BRAKE", 5)).isPresent();
    }
}
