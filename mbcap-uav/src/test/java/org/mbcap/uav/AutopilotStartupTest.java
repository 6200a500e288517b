package org.mbcap.uav;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.mbcap.copter.FlightMode;
import org.mbcap.mission.FlightPlan;
import org.mbcap.mission.FlightPlans;
import org.mbcap.mission.Mission;
import org.mbcap.mission.MissionFiles;
import org.mbcap.runtime.Clock;
import org.mbcap.uav.mavlink.AutopilotClock;
import org.mbcap.uav.mavlink.CopterEvent;
import org.mbcap.uav.mavlink.LinkSpecParser;
import org.mbcap.uav.mavlink.MavlinkCopter;
import org.mbcap.uav.mavlink.MavlinkCopterConfig;
import org.mbcap.uav.mavlink.MissionItems;
import org.mbcap.uav.mavlink.TestVehicle;
import org.mbcap.uav.peer.ScriptedVehicle;

/**
 * Issue 17, against pymavlink acting as a starting ArduCopter ({@link ScriptedVehicle}): arming
 * refused with "PreArm:" texts is tried again until it is accepted, the EKF's report decides
 * when the autopilot can fly, a boot gap of 3.2 s is no link loss, the planned speed is sent
 * once AUTO has started (ArduCopter 4.x refuses it before), a reboot in flight is no landing,
 * and the clock follows the autopilot's. Each test fails with the code before the issue.
 */
class AutopilotStartupTest {

    private static final String HOME = "39.482594,-0.346265,20.0";

    private ScriptedVehicle vehicle;
    private MavlinkCopter copter;
    private final List<String> status = new CopyOnWriteArrayList<>();
    private final List<CopterEvent> events = new CopyOnWriteArrayList<>();

    @AfterEach
    void stop() {
        if (copter != null) {
            copter.close();
        }
        if (vehicle != null) {
            vehicle.close();
        }
    }

    private void connect(double clockRate, Clock clock) throws Exception {
        int port = ScriptedVehicle.freeTcpPort();
        vehicle = ScriptedVehicle.start("tcpin:127.0.0.1:" + port, HOME, clockRate);
        copter = new MavlinkCopter(LinkSpecParser.parse("tcp:127.0.0.1:" + port),
                MavlinkCopterConfig.DEFAULTS, clock);
        copter.addEventListener(events::add);
        copter.start();
        assertThat(TestVehicle.await(15, () -> copter.linkUp() && copter.home().isPresent()
                && copter.telemetry().isPresent())).as("ready; pymavlink says %s",
                        vehicle.stderr()).isTrue();
    }

    private FlightSteps steps() {
        return new FlightSteps(Clock.system(), status::add, () -> false, () -> "", r -> { });
    }

    private static Mission mission() throws Exception {
        return MissionFiles.read(ScriptedVehicle.moduleDir()
                .resolveSibling("scenarios/examples/missions/quad.waypoints"));
    }

    @Test
    void armingRefusedWhileTheAutopilotStartsIsTriedAgainAndItsReasonShown() throws Exception {
        connect(1, Clock.system());
        vehicle.send("prearm 4 PreArm: Need 3D Fix");
        assertThat(vehicle.awaitEvent("prearm 4", 5)).isPresent();

        long t0 = System.nanoTime();
        Optional<String> failed = steps().takeOff(copter, 10, 5, 60);
        double took = (System.nanoTime() - t0) / 1e9;

        assertThat(failed).as("status: %s", status).isEmpty();
        assertThat(vehicle.events("arm_refused")).hasSize(4);
        assertThat(vehicle.events("armed True")).hasSize(1);
        assertThat(vehicle.events("takeoff 10.0")).hasSize(1);
        // Four refusals, a retry every 2 s: about 8 s before the accepted arm.
        assertThat(took).isGreaterThan(7.5);
        assertThat(status).anyMatch(l -> l.matches(
                "waiting for the autopilot: PreArm: Need 3D Fix \\(\\d+ s\\)"));
        assertThat(copter.lastArmingText()).isEqualTo("PreArm: Need 3D Fix");
        // The autopilot's texts are copter events, which the logs record.
        assertThat(events).anyMatch(e -> e instanceof CopterEvent.StatusText s
                && s.text().equals("PreArm: Need 3D Fix"));
    }

    @Test
    void anAutopilotThatNeverArmsFailsAtTheStartupTimeoutWithItsReason() throws Exception {
        connect(1, Clock.system());
        vehicle.send("prearm 1000 PreArm: Compass not calibrated");
        assertThat(vehicle.awaitEvent("prearm 1000", 5)).isPresent();
        Optional<String> failed = steps().takeOff(copter, 10, 5, 7);
        assertThat(failed).hasValueSatisfying(f -> assertThat(f)
                .startsWith("the autopilot did not take off within 7 s: arming refused "
                        + "(FAILED)").endsWith("\"PreArm: Compass not calibrated\""));
        assertThat(vehicle.events("arm_refused").size()).isBetween(3, 6);
        assertThat(vehicle.events("armed")).isEmpty();
    }

    @Test
    void theEkfReportDecidesWhenTheAutopilotCanFly() throws Exception {
        connect(1, Clock.system());
        // Constant-position mode, as while ArduCopter waits for GPS: not yet.
        vehicle.send("ekf 167");
        assertThat(TestVehicle.await(5, () -> copter.ekfFlags().isPresent())).isTrue();
        assertThat(copter.ekfPositionOk()).isFalse();
        assertThat(steps().awaitCanFly(copter, 3)).hasValueSatisfying(f -> assertThat(f)
                .startsWith("the autopilot had no position estimate within 3 s"));
        // Absolute horizontal position, out of constant-position mode: it can.
        vehicle.send("ekf 831");
        assertThat(steps().awaitCanFly(copter, 5)).isEmpty();
        assertThat(copter.ekfPositionOk()).isTrue();
    }

    @Test
    void aBootGapIsNoLinkLossButASilenceOnceTheLinkIsSteadyIs() throws Exception {
        connect(1, Clock.system());
        // ArduCopter 3.5.7 is silent for 3.2 s about 4.6 s after it starts.
        assertThat(copter.linkSteady()).isFalse();
        vehicle.send("silent 3.2");
        assertThat(vehicle.awaitEvent("silent", 3)).isPresent();
        assertThat(TestVehicle.await(10, copter::linkSteady)).as("steady after the gap")
                .isTrue();
        assertThat(copter.stats().linkLosses()).isZero();
        assertThat(events).noneMatch(e -> e instanceof CopterEvent.LinkChanged l && !l.up());

        // Once steady, a real loss is reported within 3 s of the last heartbeat.
        long sentAt = System.nanoTime();
        vehicle.send("silent 6");
        assertThat(TestVehicle.await(6, () -> !copter.linkUp())).isTrue();
        assertThat((System.nanoTime() - sentAt) / 1e9).isLessThan(4.6);
        assertThat(copter.stats().linkLosses()).isEqualTo(1);
    }

    @Test
    void thePlannedSpeedIsSentOnceAutoHasStartedAndAgainAfterEachReturnToAuto()
            throws Exception {
        connect(1, Clock.system());
        copter.uploadMission(MissionItems.forUpload(mission(), copter.home().orElseThrow()))
                .get(20, TimeUnit.SECONDS);
        Optional<String> failed = steps().takeOff(copter, 6, 4, 30);
        assertThat(failed).as("status: %s", status).isEmpty();
        // ArduCopter 4.x refuses DO_CHANGE_SPEED outside AUTO, GUIDED and RTL, and starts AUTO
        // at WPNAV_SPEED: the speed went in AUTO, and was taken.
        assertThat(vehicle.events("speed")).isNotEmpty().allMatch(e -> e.equals(
                "speed 4.0 0 AUTO"));
        assertThat(copter.speedOutcome()).hasValue(
                org.mbcap.uav.mavlink.CommandResult.ACCEPTED);

        // A protocol stop and resume: AUTO again, the speed again.
        assertThat(copter.changeMode(FlightMode.BRAKE).get(10, TimeUnit.SECONDS))
                .isEqualTo(FlightMode.BRAKE);
        assertThat(copter.resumeMission()).isTrue();
        assertThat(TestVehicle.await(8, () -> vehicle.events("speed 4.0 0 AUTO").size() >= 2))
                .as("%s", vehicle.events("speed")).isTrue();
    }

    @Test
    void aRefusedPlannedSpeedLandsTheCopterAndFailsTheTakeOff() throws Exception {
        connect(1, Clock.system());
        copter.uploadMission(MissionItems.forUpload(mission(), copter.home().orElseThrow()))
                .get(20, TimeUnit.SECONDS);
        vehicle.send("refuse-speed");
        assertThat(vehicle.awaitEvent("refusing_speed", 5)).isPresent();
        Optional<String> failed = steps().takeOff(copter, 6, 4, 30);
        assertThat(failed).hasValueSatisfying(f -> assertThat(f).isEqualTo("the flight "
                + "controller refused the planned speed 4.0 m/s (DO_CHANGE_SPEED: FAILED): "
                + "landing"));
        assertThat(vehicle.awaitEvent("mode LAND", 5)).isPresent();
        assertThat(events).anyMatch(e -> e instanceof CopterEvent.SpeedNotApplied n
                && n.speed() == 4.0);
    }

    @Test
    void aRebootInFlightIsReportedAsSuchNotAsALanding() throws Exception {
        connect(1, Clock.system());
        Mission mission = mission();
        copter.uploadMission(MissionItems.forUpload(mission, copter.home().orElseThrow()))
                .get(20, TimeUnit.SECONDS);
        assertThat(steps().takeOff(copter, 6, 4, 30)).isEmpty();
        assertThat(TestVehicle.await(5, () -> copter.stats().link().messagesReceived() > 0
                && copter.mode() == FlightMode.AUTO)).isTrue();
        FlightPlan plan = FlightPlans.from(new Mission(copter.home(), mission.items(),
                mission.plannedSpeed()), copter.projection().orElseThrow(),
                copter.home().orElseThrow().altitude(), 15);
        Thread.sleep(2000);  // a few SYSTEM_TIMEs (1 Hz) before the reboot
        vehicle.send("reboot");
        FlightSteps.Outcome end = steps().flyUntilLanded(copter, mission, plan,
                FlightEnd.LAND);
        assertThat(end.end()).isEqualTo(FlightSteps.End.FAILED);
        assertThat(end.reason()).isEqualTo("the flight controller rebooted in flight");
        // The event is told to listeners just after the count moves (outside the lock).
        assertThat(TestVehicle.await(2, () -> events.stream()
                .anyMatch(e -> e instanceof CopterEvent.Rebooted))).as("%s", events).isTrue();
        assertThat(copter.stats().reboots()).isEqualTo(1);
    }

    @Test
    void theClockFollowsTheAutopilotsClockNotTheSpeedupAskedFor() throws Exception {
        // Asked 5x; the "SITL" keeps up only 2.5x.
        AutopilotClock clock = new AutopilotClock(Clock.system(), 5);
        connect(2.5, clock);
        copter.addAutopilotTimeListener(ms -> clock.onAutopilotTime("fc", ms));
        assertThat(TestVehicle.await(8, () -> Math.abs(clock.rate() - 2.5) < 0.15))
                .as("rate %s", clock.rate()).isTrue();
        long v0 = clock.nanoTime();
        long w0 = System.nanoTime();
        Thread.sleep(2000);
        double ratio = (clock.nanoTime() - v0) / (double) (System.nanoTime() - w0);
        assertThat(ratio).isCloseTo(2.5, within(0.2));
        assertThat(clock.measuredRate().orElseThrow()).isCloseTo(2.5, within(0.15));
    }
}
