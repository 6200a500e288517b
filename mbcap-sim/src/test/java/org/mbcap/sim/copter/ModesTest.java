package org.mbcap.sim.copter;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.UtmPoint;

/** BRAKE, GUIDED, AUTO resume, LOITER, LAND and RTL (mavlink-notes §2.4-2.5). */
class ModesTest {

    /** 4.x's defaults with a 0.1 s command latency, two 50 ms steps: the latency is visible. */
    private static final CopterConfig DEFAULTS = CopterConfig.ARDUCOPTER_DEFAULTS.toBuilder()
            .commandLatency(0.1).build();

    private static Flight cruising() {
        Flight f = Flight.over(DEFAULTS, Wind.CALM, 0.05, Flight.at(800, 0), Flight.at(800, 400));
        f.takeOff();
        f.run(20);
        return f;
    }

    @Test
    void guidedGoToArrivesWithinOneMetreAndStopsThere() {
        Flight f = cruising();
        UtmPoint target = new UtmPoint(150, 60, 30);
        assertThat(f.copter.goTo(target)).isTrue();
        f.runUntil(() -> f.copter.truePosition().distance2d(target) <= 1.0
                && Math.abs(f.copter.truePosition().z() - target.z()) <= 1.0, 120);
        assertThat(f.copter.mode()).isEqualTo(FlightMode.GUIDED);
        f.run(10);
        assertThat(f.copter.trueGroundSpeed()).isLessThan(0.05);
        assertThat(f.copter.truePosition().distance3d(target)).isLessThan(0.05);
    }

    @Test
    void goToFromHoverFliesStraightAtPlannedSpeed() {
        Flight f = cruising();
        f.copter.brake();
        f.runUntil(() -> f.copter.trueGroundSpeed() < 0.05, 30);
        UtmPoint from = f.copter.truePosition();
        UtmPoint target = new UtmPoint(from.x() - 300, from.y(), from.z());
        f.copter.goTo(target);
        double[] top = {0};
        double[] off = {0};
        f.run(45, c -> {
            top[0] = Math.max(top[0], c.trueGroundSpeed());
            off[0] = Math.max(off[0], Math.abs(c.truePosition().y() - from.y()));
        });
        assertThat(top[0]).isCloseTo(10, within(0.05));
        assertThat(off[0]).isLessThan(0.01);
        assertThat(f.copter.truePosition().distance2d(target)).isLessThan(0.1);
    }

    @Test
    void resumeAfterBrakeContinuesTheMissionToItsEnd() {
        Flight f = cruising();
        f.copter.brake();
        f.run(0.05);
        assertThat(f.copter.mode()).isEqualTo(FlightMode.AUTO);
        f.run(0.1);
        assertThat(f.copter.mode()).isEqualTo(FlightMode.BRAKE);
        f.runUntil(() -> f.copter.trueGroundSpeed() <= 0.1, 30);
        f.run(5);
        assertThat(f.copter.lastReachedSeq()).isEqualTo(1);
        assertThat(f.copter.resumeMission()).isTrue();
        f.runUntil(() -> f.copter.lastReachedSeq() == 2, 200);
        assertThat(f.copter.mode()).isEqualTo(FlightMode.AUTO);
        f.runUntil(f.copter::finished, 300);
        assertThat(f.copter.truePosition().distance2d(Flight.at(800, 400))).isLessThan(1.0);
        assertThat(f.copter.reachedSeqs()).containsExactly(1, 2, 3, 4);
    }

    /**
     * A brake during the final LAND item (the collision detector's stop can come after the
     * last waypoint, before it knows), then AUTO: the landing is flown again from where the
     * copter stopped, to touch-down and disarm, as ArduCopter restarts the current command.
     */
    @Test
    void resumeAfterBrakeDuringTheFinalLandLandsAndDisarms() {
        Flight f = cruising();
        f.runUntil(() -> f.copter.lastReachedSeq() == 3 && f.copter.currentSeq() == 4, 200);
        f.run(2);
        double descending = f.copter.truePosition().z();
        assertThat(f.copter.brake()).isTrue();
        f.run(5);
        assertThat(f.copter.mode()).isEqualTo(FlightMode.BRAKE);
        double held = f.copter.truePosition().z();
        assertThat(held).isLessThan(descending).isGreaterThan(Flight.HOME.z() + 1);
        f.run(5);
        assertThat(f.copter.truePosition().z()).isCloseTo(held, within(0.1));
        assertThat(f.copter.resumeMission()).isTrue();
        f.runUntil(f.copter::finished, 120);
        assertThat(f.copter.reachedSeqs()).containsExactly(1, 2, 3, 4);
        assertThat(f.copter.truePosition().distance2d(Flight.at(800, 400))).isLessThan(1.0);
    }

    @Test
    void resumeAfterMovingAsideFliesBackTowardTheCurrentWaypoint() {
        Flight f = cruising();
        f.copter.goTo(new UtmPoint(300, -40, 20));
        f.run(40);
        f.copter.resumeMission();
        f.runUntil(() -> f.copter.lastReachedSeq() == 2, 200);
        // From the side, the turn at (800, 0) onto the north leg is still cut, not skipped.
        assertThat(f.copter.truePosition().distance2d(Flight.at(800, 0))).isLessThan(60);
        f.runUntil(f.copter::finished, 300);
    }

    @Test
    void resumeWhileAlreadyInAutoChangesNothing() {
        Flight a = cruising();
        Flight b = cruising();
        assertThat(b.copter.resumeMission()).isTrue();
        a.run(30);
        b.run(30);
        // Only the step the command splits differs, by rounding.
        assertThat(b.copter.truePosition().distance3d(a.copter.truePosition())).isLessThan(1e-6);
    }

    @Test
    void loiterStopsAndHoldsLikeBrake() {
        Flight f = cruising();
        assertThat(f.copter.loiter()).isTrue();
        f.run(20);
        assertThat(f.copter.mode()).isEqualTo(FlightMode.LOITER);
        UtmPoint held = f.copter.truePosition();
        f.run(20);
        assertThat(f.copter.truePosition().distance3d(held)).isLessThan(0.01);
        assertThat(held.z()).isCloseTo(Flight.ALTITUDE, within(0.01));
    }

    @Test
    void landStopsHorizontallyThenDescendsAndDisarmsOnTouchDown() {
        Flight f = cruising();
        UtmPoint at = f.copter.truePosition();
        assertThat(f.copter.land()).isTrue();
        f.runUntil(() -> !f.copter.armed(), 120);
        assertThat(f.copter.landed()).isTrue();
        assertThat(f.copter.mode()).isEqualTo(FlightMode.LAND);
        double along = f.copter.truePosition().x() - at.x();
        // LAND holds LOITER's stopping point from 10 m/s (LOIT_ACC_MAX 5 m/s²: 12.5 m).
        assertThat(along).isBetween(10.0, 16.0);
        assertThat(f.copter.truePosition().z()).isZero();
        assertThat(f.copter.finished()).as("mission not done").isFalse();
    }

    @Test
    void returnToLaunchClimbsToRtlAltitudeFliesHomeAndLands() {
        Flight f = Flight.over(DEFAULTS, Wind.CALM, 0.05, Flight.at(0, 400));
        f.copter.arm();
        f.copter.startMission();
        f.runUntil(() -> f.copter.lastReachedSeq() == 1, 60);
        f.run(20);
        f.copter.setParam("RTL_ALT", 4000);
        assertThat(f.copter.returnToLaunch()).isTrue();
        double[] top = {0};
        f.runUntil(() -> {
            top[0] = Math.max(top[0], f.copter.truePosition().z());
            return !f.copter.armed();
        }, 300);
        assertThat(top[0]).isCloseTo(40, within(0.5));
        assertThat(f.copter.truePosition().distance2d(Flight.HOME)).isLessThan(1.0);
        assertThat(f.copter.mode()).isEqualTo(FlightMode.RTL);
    }

    @Test
    void speedChangeInFlightChangesTheCruiseSpeed() {
        Flight f = cruising();
        assertThat(f.copter.setSpeed(4)).isTrue();
        f.run(20);
        assertThat(f.copter.trueGroundSpeed()).isCloseTo(4, within(0.02));
        // 4.7's SITL quad holds at most 10 m/s at ANGLE_MAX 30 deg (docs/copter-test).
        f.copter.setSpeed(8);
        f.run(20);
        assertThat(f.copter.trueGroundSpeed()).isCloseTo(8, within(0.05));
        assertThat(f.copter.mode()).isEqualTo(FlightMode.AUTO);
    }
}
