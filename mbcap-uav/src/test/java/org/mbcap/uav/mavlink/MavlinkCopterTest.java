package org.mbcap.uav.mavlink;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import io.dronefleet.mavlink.common.MavSeverity;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.RequestDataStream;
import io.dronefleet.mavlink.common.SetMode;
import io.dronefleet.mavlink.common.SetPositionTargetGlobalInt;
import io.dronefleet.mavlink.common.Statustext;
import io.dronefleet.mavlink.minimal.Heartbeat;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.mission.Mission;
import org.mbcap.mission.MissionCommand;
import org.mbcap.mission.MissionFrame;
import org.mbcap.mission.MissionItem;
import org.mbcap.runtime.Clock;

/** MavlinkCopter against an in-test flight controller over real loopback TCP. */
class MavlinkCopterTest {

    static final GeoPoint HOME = new GeoPoint(39.482, -0.346, 20.0);

    private TestVehicle vehicle;
    private MavlinkCopter copter;
    private final List<CopterEvent> events = new CopyOnWriteArrayList<>();

    @BeforeEach
    void start() throws Exception {
        vehicle = new TestVehicle(HOME.latitudeDeg(), HOME.longitudeDeg(), HOME.altitude());
    }

    @AfterEach
    void stop() {
        if (copter != null) {
            copter.close();
        }
        vehicle.close();
    }

    private MavlinkCopter connect(MavlinkCopterConfig config) throws Exception {
        copter = new MavlinkCopter(LinkSpecParser.parse(vehicle.spec()), config, Clock.system());
        copter.addEventListener(events::add);
        copter.start();
        assertThat(TestVehicle.await(10, () -> copter.linkUp() && copter.home().isPresent()
                && copter.telemetry().isPresent())).as("link, home and telemetry").isTrue();
        return copter;
    }

    @Test
    void requestsItsStreamsAndGivesTelemetryInTheUtmPlaneOfHome() throws Exception {
        connect(MavlinkCopterConfig.DEFAULTS);
        // No telemetry comes unasked (mavlink-notes §2.3): both ways of asking were used.
        assertThat(vehicle.intervalUs(33)).isEqualTo(250_000);
        assertThat(vehicle.intervalUs(24)).isEqualTo(1_000_000);
        assertThat(vehicle.received(RequestDataStream.class)).anyMatch(r -> r.reqStreamId() == 6
                && r.reqMessageRate() == 4 && r.startStop() == 1);
        assertThat(vehicle.received(Heartbeat.class)).allMatch(h -> h.type().value() == 6
                && h.autopilot().value() == 8);

        UtmProjection utm = copter.projection().orElseThrow();
        assertThat(utm.zone()).isEqualTo(30);
        Telemetry t = copter.telemetry().orElseThrow();
        UtmPoint expected = utm.toUtm(new GeoPoint(HOME.latitudeDeg(), HOME.longitudeDeg(), 0));
        assertThat(t.position().distance2d(expected)).isLessThan(0.05);
        assertThat(t.position().z()).isEqualTo(0.0);
        assertThat(t.mode()).isEqualTo(FlightMode.STABILIZE);
        assertThat(t.armed()).isFalse();
        assertThat(TestVehicle.await(3, () -> copter.telemetry().orElseThrow().battery()
                .isPresent())).isTrue();
        assertThat(copter.telemetry().orElseThrow().battery().getAsDouble()).isEqualTo(0.87);
        assertThat(copter.gpsFix()).isTrue();
        assertThat(copter.home().orElseThrow().altitude()).isEqualTo(20.0);
        assertThat(copter.vehicleSystemId()).contains(1);
    }

    @Test
    void aModeChangeIsRetriedUntilTheHeartbeatConfirmsIt() throws Exception {
        connect(MavlinkCopterConfig.DEFAULTS);
        vehicle.ignoreModeRequests(2);
        FlightMode confirmed = copter.changeMode(FlightMode.GUIDED).get(10, TimeUnit.SECONDS);
        assertThat(confirmed).isEqualTo(FlightMode.GUIDED);
        assertThat(copter.mode()).isEqualTo(FlightMode.GUIDED);
        // Try 1 DO_SET_MODE (ignored), try 2 SET_MODE (ignored), try 3 DO_SET_MODE, taken.
        // The 1 Hz heartbeat that confirms it may come just after the next 1 s retry, which
        // then goes out as a fourth try, a SET_MODE for the same mode.
        long retries = copter.stats().modeRetries();
        assertThat(retries).isBetween(2L, 3L);
        assertThat(vehicle.commands(176)).hasSize(2);
        assertThat(vehicle.received(SetMode.class)).hasSize((int) retries - 1)
                .allMatch(m -> m.customMode() == 4 && m.baseMode().value() == 1);
        assertThat(events).anyMatch(e -> e instanceof CopterEvent.ModeChanged m
                && m.to() == FlightMode.GUIDED);
    }

    @Test
    void aModeNeverConfirmedFailsAfterFiveTries() throws Exception {
        connect(MavlinkCopterConfig.DEFAULTS);
        vehicle.ignoreModeRequests(100);
        assertThat(copter.brake()).isTrue();  // handed over; the confirmation is later
        assertThat(TestVehicle.await(10, () -> events.stream().anyMatch(
                e -> e instanceof CopterEvent.ModeNotConfirmed n
                        && n.wanted() == FlightMode.BRAKE))).isTrue();
        assertThat(vehicle.commands(176).size() + vehicle.received(SetMode.class).size())
                .isEqualTo(5);
        assertThat(copter.mode()).isEqualTo(FlightMode.STABILIZE);
    }

    /**
     * Brake, then resume before the heartbeat shows BRAKE (the detector's "last waypoint came
     * while braking", NetnsEndToEndIT): the vehicle takes BRAKE, so AUTO must still be sent.
     */
    @Test
    void resumingBeforeTheHeartbeatShowsTheBrakeStillSendsAuto() throws Exception {
        connect(MavlinkCopterConfig.DEFAULTS);
        assertThat(copter.changeMode(FlightMode.AUTO).get(5, TimeUnit.SECONDS))
                .isEqualTo(FlightMode.AUTO);
        long heartbeats = copter.stats().heartbeats();
        assertThat(copter.brake()).isTrue();
        assertThat(copter.resumeMission()).isTrue();  // the last heartbeat still says AUTO
        // The second heartbeat from now was sent after the vehicle handled both requests.
        assertThat(TestVehicle.await(10, () -> copter.stats().heartbeats() >= heartbeats + 2))
                .isTrue();
        assertThat(vehicle.commands(176)).extracting(c -> (int) c.param2())
                .containsExactly(3, 17, 3);
        assertThat(vehicle.customMode()).as("the vehicle's mode").isEqualTo(3);
        assertThat(copter.mode()).isEqualTo(FlightMode.AUTO);
    }

    @Test
    void uploadAnswersMissionRequestAndTheDownloadMatches() throws Exception {
        connect(MavlinkCopterConfig.DEFAULTS);
        List<MavMissionItem> items = MissionItems.forUpload(mission(), HOME);
        UploadReport report = copter.uploadMission(items).get(10, TimeUnit.SECONDS);
        assertThat(report.items()).isEqualTo(4);
        assertThat(report.plainRequests()).isEqualTo(4);
        assertThat(report.intRequests()).isZero();
        assertThat(report.countSends()).isEqualTo(1);
        assertThat(vehicle.mission()).hasSize(4);
        assertThat(vehicle.mission().get(1).command().value()).isEqualTo(22);
        assertThat(vehicle.mission().get(2).frame().value()).isEqualTo(3);
        assertThat(vehicle.mission().get(2).x()).isEqualTo(394_830_000);

        List<MavMissionItem> back = copter.downloadMission().get(10, TimeUnit.SECONDS);
        assertThat(back).isEqualTo(items);
        assertThat(MissionItems.difference(items, back)).isEmpty();
    }

    @Test
    void uploadAnswersMissionRequestIntToo() throws Exception {
        connect(MavlinkCopterConfig.DEFAULTS);
        vehicle.requestItemsWithInt(true);
        UploadReport report = copter.uploadMission(MissionItems.forUpload(mission(), HOME))
                .get(10, TimeUnit.SECONDS);
        assertThat(report.intRequests()).isEqualTo(4);
        assertThat(report.plainRequests()).isZero();
    }

    @Test
    void aRefusedUploadFailsWithTheVehiclesReason() throws Exception {
        connect(MavlinkCopterConfig.DEFAULTS);
        vehicle.uploadResult(4);
        assertThatThrownBy(() -> copter.uploadMission(MissionItems.forUpload(mission(), HOME))
                .get(10, TimeUnit.SECONDS))
                .isInstanceOf(ExecutionException.class)
                .cause().isInstanceOf(MissionTransferException.class)
                .hasMessage("mission upload failed: the vehicle answered MAV_MISSION_NO_SPACE");
    }

    @Test
    void anUnansweredUploadIsRetriedThenFails() throws Exception {
        connect(MavlinkCopterConfig.DEFAULTS);
        vehicle.answerMissionCount(false);
        long t0 = System.nanoTime();
        assertThatThrownBy(() -> copter.uploadMission(MissionItems.forUpload(mission(), HOME))
                .get(15, TimeUnit.SECONDS))
                .cause().hasMessageContaining("no MISSION_REQUEST after 5 MISSION_COUNTs");
        assertThat((System.nanoTime() - t0) / 1e9).isBetween(7.0, 9.5);
        assertThat(vehicle.received(MissionCount.class)).hasSize(5);
    }

    @Test
    void goToSwitchesToGuidedAndSendsAPositionTarget() throws Exception {
        connect(MavlinkCopterConfig.DEFAULTS);
        assertThat(copter.armDisarm(true).get(5, TimeUnit.SECONDS))
                .isEqualTo(CommandResult.ACCEPTED);
        UtmProjection utm = copter.projection().orElseThrow();
        UtmPoint start = copter.telemetry().orElseThrow().position();
        UtmPoint target = new UtmPoint(start.x(), start.y() + 20, 5);
        assertThat(copter.goTo(target)).isTrue();
        assertThat(TestVehicle.await(10, () -> copter.telemetry().orElseThrow().position()
                .distance3d(target) < 1.0)).as("flew to the target").isTrue();
        SetPositionTargetGlobalInt sent = vehicle.received(SetPositionTargetGlobalInt.class)
                .get(0);
        assertThat(sent.typeMask().value()).isEqualTo(3576);
        assertThat(sent.coordinateFrame().value()).isEqualTo(6);
        GeoPoint geo = utm.toGeo(target);
        assertThat(sent.latInt()).isEqualTo((int) Math.round(geo.latitudeDeg() * 1e7));
        assertThat(sent.alt()).isEqualTo(5f);
        assertThat(copter.mode()).isEqualTo(FlightMode.GUIDED);
    }

    @Test
    void fliesAMissionAndTracksEveryReachedItem() throws Exception {
        connect(MavlinkCopterConfig.DEFAULTS);
        vehicle.speed(15);
        copter.uploadMission(MissionItems.forUpload(mission(), HOME)).get(10, TimeUnit.SECONDS);
        assertThat(copter.setSpeed(15)).isTrue();
        assertThat(copter.changeMode(FlightMode.GUIDED).get(5, TimeUnit.SECONDS))
                .isEqualTo(FlightMode.GUIDED);
        assertThat(copter.armDisarm(true).get(5, TimeUnit.SECONDS))
                .isEqualTo(CommandResult.ACCEPTED);
        assertThat(copter.takeoff(10).get(5, TimeUnit.SECONDS)).isEqualTo(CommandResult.ACCEPTED);
        assertThat(TestVehicle.await(10, () -> copter.telemetry().orElseThrow().position().z()
                > 9)).isTrue();
        assertThat(copter.resumeMission()).isTrue();
        assertThat(TestVehicle.await(20, () -> !copter.armed()
                && copter.telemetry().orElseThrow().position().z() == 0)).as("landed").isTrue();
        List<Integer> reached = new ArrayList<>();
        events.forEach(e -> {
            if (e instanceof CopterEvent.ItemReached r) {
                reached.add(r.seq());
            }
        });
        assertThat(reached).containsExactly(1, 2);
        assertThat(copter.lastReachedSeq()).isEqualTo(2);
        assertThat(copter.telemetry().orElseThrow().lastReachedSeq()).isEqualTo(2);
        assertThat(copter.missionCurrent()).isEqualTo(3);
        assertThat(events).anyMatch(e -> e instanceof CopterEvent.CommandDone d
                && d.command() == 178 && d.result() == CommandResult.ACCEPTED);
    }

    @Test
    void aLostHeartbeatIsReportedInThreeSecondsAndCommandsAreRefused() throws Exception {
        connect(MavlinkCopterConfig.DEFAULTS);
        // Three seconds once the link is steady (five heartbeats); a boot gap before that is
        // given 5 s (AutopilotStartupTest).
        assertThat(TestVehicle.await(8, copter::linkSteady)).isTrue();
        vehicle.silent(true);
        long silentAt = System.nanoTime();
        assertThat(TestVehicle.await(6, () -> !copter.linkUp())).isTrue();
        double after = (System.nanoTime() - silentAt) / 1e9;
        // The last heartbeat came about 1 s before the silence (later on a loaded host, as
        // the vehicle's loop sleeps 50 ms a turn); lost 3 s after it, as the reason says.
        assertThat(after).isBetween(1.5, 4.2);
        // The flag drops first; listeners hear of it just after, on the link's thread.
        TestVehicle.await(5, () -> events.stream().anyMatch(e ->
                e instanceof CopterEvent.LinkChanged l && !l.up()));
        assertThat(events).anyMatch(e -> e instanceof CopterEvent.LinkChanged l && !l.up()
                && l.reason().startsWith("no heartbeat for 3."));
        assertThat(copter.brake()).isFalse();
        assertThat(copter.goTo(new UtmPoint(0, 0, 0))).isFalse();
        assertThat(copter.arm()).isFalse();
        assertThat(copter.command(400, 1).get()).isEqualTo(CommandResult.LINK_DOWN);

        // Silent telemetry may already have been asked for again before the loss.
        long requestsWhileDown = copter.stats().streamRequests();
        vehicle.silent(false);
        assertThat(TestVehicle.await(3, copter::linkUp)).isTrue();
        assertThat(TestVehicle.await(5, () -> events.stream().anyMatch(e ->
                e instanceof CopterEvent.LinkChanged l && l.up() && l.timeNanos() > silentAt)))
                .as("link up again, heard by the listeners").isTrue();
        assertThat(copter.brake()).isTrue();
        assertThat(copter.stats().linkLosses()).isEqualTo(1);
        assertThat(copter.stats().streamRequests()).isEqualTo(requestsWhileDown + 1);
    }

    @Test
    void aSilentTcpLinkIsReopened() throws Exception {
        connect(MavlinkCopterConfig.DEFAULTS.withTimeouts(1.0, 2.0));
        assertThat(TestVehicle.await(8, copter::linkSteady)).isTrue();
        vehicle.silent(true);
        assertThat(TestVehicle.await(6, () -> copter.stats().reopens() >= 1)).isTrue();
        vehicle.silent(false);
        assertThat(TestVehicle.await(8, copter::linkUp)).isTrue();
        assertThat(copter.stats().link().connects()).isGreaterThanOrEqualTo(2);
    }

    @Test
    void aDroppedConnectionIsReportedAtOnceAndReconnected() throws Exception {
        connect(MavlinkCopterConfig.DEFAULTS);
        long t0 = System.nanoTime();
        vehicle.dropConnection();
        assertThat(TestVehicle.await(2, () -> !copter.linkUp())).isTrue();
        assertThat((System.nanoTime() - t0) / 1e9).isLessThan(1.5);
        assertThat(TestVehicle.await(5, copter::linkUp)).isTrue();
        assertThat(copter.stats().link().connects()).isEqualTo(2);
        assertThat(events).anyMatch(e -> e instanceof CopterEvent.LinkChanged l && !l.up()
                && l.reason().startsWith("link closed"));
    }

    @Test
    void aVehicleThatGoesAwayAndComesBackIsReconnectedWithBackoff() throws Exception {
        connect(MavlinkCopterConfig.DEFAULTS);
        int port = vehicle.port();
        vehicle.close();
        assertThat(TestVehicle.await(3, () -> !copter.linkUp())).isTrue();
        Thread.sleep(3000);  // the vehicle stays away for a while: several refused connects
        assertThat(copter.lastLinkError()).contains("cannot connect");
        vehicle = new TestVehicle(port, HOME.latitudeDeg(), HOME.longitudeDeg(),
                HOME.altitude());
        long back = System.nanoTime();
        assertThat(TestVehicle.await(10, copter::linkUp)).isTrue();
        // Back-off is at most 4 s: a try just missed is followed by one within 4 s, plus the
        // handshake, with 2 s of slack for a loaded host (the wait above is longer, so this
        // is what checks the back-off).
        assertThat((System.nanoTime() - back) / 1e9).isLessThan(6.0);
    }

    @Test
    void garbageBetweenFramesIsSkippedCountedAndHarmless() throws Exception {
        connect(MavlinkCopterConfig.DEFAULTS);
        LinkStats before = copter.stats().link();
        byte[] garbage = FrameDecoderTest.garbage(100);
        byte[] truncated = java.util.Arrays.copyOf(FrameDecoderTest.frame(
                FrameDecoderTest.heartbeat()), 12);
        byte[] unknown = FrameDecoderTest.unknownFrame();
        vehicle.writeRaw(garbage);
        vehicle.writeRaw(truncated);
        vehicle.writeRaw(unknown);
        vehicle.send(Statustext.builder().severity(MavSeverity.MAV_SEVERITY_INFO)
                .text("still here").build());
        assertThat(TestVehicle.await(5, () -> events.stream().anyMatch(e ->
                e instanceof CopterEvent.StatusText s && s.text().equals("still here"))))
                .isTrue();
        long expected = before.bytesSkipped() + garbage.length + truncated.length
                + unknown.length;
        assertThat(TestVehicle.await(3, () -> copter.stats().link().bytesSkipped()
                == expected)).as("skipped %d, expected %d",
                copter.stats().link().bytesSkipped(), expected).isTrue();
        LinkStats after = copter.stats().link();
        assertThat(after.unknownMessages() - before.unknownMessages()).isEqualTo(1);
        assertThat(after.crcErrors()).isGreaterThan(before.crcErrors());
        assertThat(after.handlerErrors()).isZero();
        long messages = after.messagesReceived();
        assertThat(TestVehicle.await(3, () -> copter.stats().link().messagesReceived()
                > messages + 3)).as("the reader goes on").isTrue();
        assertThat(copter.linkUp()).isTrue();
    }

    @Test
    void theProjectionCanBeFixedForTheFleet() throws Exception {
        UtmProjection zone31 = UtmProjection.of(31, true);
        connect(MavlinkCopterConfig.DEFAULTS.withProjection(zone31));
        assertThat(copter.projection()).contains(zone31);
        UtmPoint p = copter.telemetry().orElseThrow().position();
        assertThat(p.distance2d(zone31.toUtm(HOME))).isLessThan(0.05);
    }

    /** Take-off to 10 m, a waypoint 111 m north, land there. */
    static Mission mission() {
        return new Mission(Optional.of(HOME), List.of(
                MissionItem.of(MissionCommand.TAKEOFF, MissionFrame.GLOBAL_RELATIVE_ALT,
                        new GeoPoint(0, 0, 10)),
                MissionItem.of(MissionCommand.WAYPOINT, MissionFrame.GLOBAL_RELATIVE_ALT,
                        new GeoPoint(39.483, -0.346, 10)),
                MissionItem.of(MissionCommand.LAND, MissionFrame.GLOBAL_RELATIVE_ALT,
                        new GeoPoint(0, 0, 0))), Optional.empty());
    }
}
