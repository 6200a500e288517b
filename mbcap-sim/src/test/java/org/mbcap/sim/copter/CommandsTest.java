package org.mbcap.sim.copter;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.UtmPoint;

/** Commands that cannot be carried out return false and change nothing (mavlink-notes §2.4). */
class CommandsTest {

    /** 4.x's defaults with a 0.1 s command latency, two 50 ms steps: the latency is visible. */
    private static final CopterConfig DEFAULTS = CopterConfig.ARDUCOPTER_DEFAULTS.toBuilder()
            .commandLatency(0.1).build();

    private static Flight onTheGround() {
        return Flight.over(DEFAULTS, Wind.CALM, 0.05, Flight.at(200, 0));
    }

    @Test
    void setSpeedRefusesSpeedsOutsideOneToFifteen() {
        VirtualCopter c = onTheGround().copter;
        assertThat(c.setSpeed(0)).isFalse();
        assertThat(c.setSpeed(0.99)).isFalse();
        assertThat(c.setSpeed(20)).isFalse();
        assertThat(c.setSpeed(15.01)).isFalse();
        assertThat(c.setSpeed(Double.NaN)).isFalse();
        assertThat(c.setSpeed(-5)).isFalse();
        assertThat(c.setSpeed(1)).isTrue();
        assertThat(c.setSpeed(15)).isTrue();
    }

    @Test
    void setSpeedWorksWhileDisarmedAsArduSimSetsItAtStartUp() {
        Flight f = onTheGround();
        assertThat(f.copter.setSpeed(5)).isTrue();
        f.run(0.2);
        assertThat(f.copter.config().wpSpeed()).isEqualTo(5.0);
        assertThat(f.copter.param("WPNAV_SPEED")).hasValue(500.0);
    }

    @Test
    void flightCommandsWhileDisarmedReturnFalseAndDoNothing() {
        Flight f = onTheGround();
        VirtualCopter c = f.copter;
        assertThat(c.goTo(new UtmPoint(10, 10, 10))).isFalse();
        assertThat(c.brake()).isFalse();
        assertThat(c.loiter()).isFalse();
        assertThat(c.land()).isFalse();
        assertThat(c.returnToLaunch()).isFalse();
        assertThat(c.resumeMission()).isFalse();
        assertThat(c.startMission()).isFalse();
        assertThat(c.goTo(null)).isFalse();
        f.run(5);
        assertThat(c.mode()).isEqualTo(FlightMode.STABILIZE);
        assertThat(c.truePosition()).isEqualTo(Flight.HOME);
    }

    @Test
    void flightCommandsOnTheGroundArmedButNotFlyingReturnFalse() {
        Flight f = onTheGround();
        f.copter.arm();
        f.run(1);
        assertThat(f.copter.armed()).isTrue();
        assertThat(f.copter.goTo(new UtmPoint(10, 10, 10))).isFalse();
        assertThat(f.copter.brake()).isFalse();
        assertThat(f.copter.land()).isFalse();
    }

    @Test
    void startMissionNeedsATakeOffFirst() {
        CopterMission noTakeoff = new CopterMission(Flight.HOME,
                List.of(Leg.waypoint(1, Flight.at(50, 0))));
        Flight f = new Flight(Flight.copter(DEFAULTS, noTakeoff, Wind.CALM), 0.05);
        assertThat(f.copter.arm()).isTrue();
        assertThat(f.copter.startMission()).isFalse();
        f.run(2);
        assertThat(f.copter.landed()).isTrue();
        assertThat(f.copter.mode()).isEqualTo(FlightMode.STABILIZE);
    }

    @Test
    void armThenStartInTheSameInstantBothTakeEffectAfterTheLatency() {
        Flight f = onTheGround();
        assertThat(f.copter.arm()).isTrue();
        assertThat(f.copter.startMission()).isTrue();
        assertThat(f.copter.armed()).as("not before the latency").isFalse();
        f.run(0.05);
        assertThat(f.copter.armed()).isFalse();
        f.run(0.05);
        assertThat(f.copter.armed()).isTrue();
        assertThat(f.copter.mode()).isEqualTo(FlightMode.AUTO);
    }

    @Test
    void aCommandTakesEffectExactlyOneLatencyAfterTheCallWhateverTheStep() {
        for (double dt : new double[] {0.02, 0.05, 0.1}) {
            double quick = brakeDistance(DEFAULTS, dt);
            double late = brakeDistance(DEFAULTS.toBuilder().commandLatency(0.33).build(), dt);
            // 0.23 s more at 10 m/s before the stop begins.
            assertThat(late - quick).as("dt %s: %s then %s", dt, quick, late).isCloseTo(2.3,
                    within(0.1));
        }
    }

    private static double brakeDistance(CopterConfig config, double dt) {
        Flight f = Flight.over(config, Wind.CALM, dt, Flight.at(2000, 0));
        f.takeOff();
        f.run(30);
        UtmPoint at = f.copter.truePosition();
        f.copter.brake();
        f.runUntil(() -> f.copter.trueGroundSpeed() <= 0.1, 30);
        return at.distance2d(f.copter.truePosition());
    }

    @Test
    void disarmOnlyOnTheGround() {
        Flight f = onTheGround();
        f.takeOff();
        assertThat(f.copter.disarm()).isFalse();
        f.run(1);
        assertThat(f.copter.armed()).isTrue();
        Flight g = onTheGround();
        g.copter.arm();
        g.run(1);
        assertThat(g.copter.disarm()).isTrue();
        g.run(1);
        assertThat(g.copter.armed()).isFalse();
    }

    @Test
    void advanceRejectsAnAbsurdStep() {
        VirtualCopter c = onTheGround().copter;
        assertThatThrownBy(() -> c.advance(1, 0))
                .isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> c.advance(1, Double.NaN))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
