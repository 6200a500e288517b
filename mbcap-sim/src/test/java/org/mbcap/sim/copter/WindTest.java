package org.mbcap.sim.copter;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.mbcap.geo.UtmPoint;

/** Constant wind (reference §7.6) against a mission flown east at 10 m/s. */
class WindTest {

    private static final CopterConfig DEFAULTS = CopterConfig.ARDUCOPTER_DEFAULTS;

    /** Flies east for 40 s after take-off; returns {mean ground speed, top, cross-track}. */
    private static double[] cruiseEast(Wind wind) {
        Flight f = Flight.over(DEFAULTS, wind, 0.05, Flight.at(5000, 0));
        f.takeOff();
        f.run(20);
        UtmPoint start = f.copter.truePosition();
        double[] top = {0};
        double[] cross = {0};
        f.run(40, c -> {
            top[0] = Math.max(top[0], c.trueGroundSpeed());
            cross[0] = Math.max(cross[0], Math.abs(c.truePosition().y()));
        });
        return new double[] {start.distance2d(f.copter.truePosition()) / 40, top[0], cross[0]};
    }

    @Test
    void twentyMetrePerSecondHeadwindSlowsTheGroundSpeedWellBelowThePlannedTen() {
        double[] r = cruiseEast(new Wind(90, 20));
        assertThat(r[0]).isBetween(0.5, 5.0);
        assertThat(DEFAULTS.maxAirSpeed()).isCloseTo(22, within(0.01));
        assertThat(r[0]).isCloseTo(DEFAULTS.maxAirSpeed() - 20, within(0.3));
    }

    @Test
    void tailwindDoesNotMakeItOvershootThePlannedGroundSpeed() {
        double[] r = cruiseEast(new Wind(270, 20));
        assertThat(r[0]).isCloseTo(10, within(0.1));
        assertThat(r[1]).isLessThan(10.3);
    }

    @Test
    void moderateCrosswindIsCompensatedFully() {
        double[] r = cruiseEast(new Wind(0, 12));
        assertThat(r[0]).isCloseTo(10, within(0.1));
        assertThat(r[2]).isLessThan(0.1);
    }

    @Test
    void crosswindBeyondTheLeanLimitCostsSomeSpeedAndTrack() {
        double[] r = cruiseEast(new Wind(0, 20));
        // 10 m/s over the ground plus 20 m/s across needs 22.4 m/s of air speed (> 22).
        assertThat(r[0]).isBetween(8.0, 10.0);
        assertThat(r[1]).isLessThan(10.3);
    }

    @Test
    void headwindTakeOffStillClimbsAndHoldsPosition() {
        Flight f = Flight.over(DEFAULTS, new Wind(45, 15), 0.05, Flight.at(300, 0));
        f.takeOff();
        assertThat(f.copter.truePosition().distance2d(Flight.HOME)).isLessThan(0.5);
    }

    @Test
    void brakeHoldsPositionInAWindItCanOvercome() {
        assertThat(driftWhileHolding(new Wind(90, 20))).isLessThan(0.2);
        assertThat(driftWhileHolding(new Wind(200, 20))).isLessThan(0.2);
    }

    @Test
    void brakeDriftsDownwindInAWindStrongerThanTheCopterCanFly() {
        // 25 m/s needs more air speed than 22 m/s at 30° lean: about 3 m/s of drift.
        assertThat(driftWhileHolding(new Wind(90, 25))).isBetween(50.0, 110.0);
    }

    @Test
    void steeperLeanLimitLetsItHoldAStrongerWind() {
        CopterConfig steep = DEFAULTS.toBuilder().angleMaxDeg(45).build();
        assertThat(steep.maxAirSpeed()).isGreaterThan(25);
        Flight f = Flight.over(steep, new Wind(90, 25), 0.05, Flight.at(5000, 0));
        f.takeOff();
        f.run(20);
        f.copter.brake();
        f.run(30);
        UtmPoint held = f.copter.truePosition();
        f.run(30);
        assertThat(held.distance2d(f.copter.truePosition())).isLessThan(0.2);
    }

    /** Flies east, brakes, waits 30 s and returns the distance moved in the next 30 s. */
    private static double driftWhileHolding(Wind wind) {
        Flight f = Flight.over(DEFAULTS, wind, 0.05, Flight.at(5000, 0));
        f.takeOff();
        f.run(20);
        f.copter.brake();
        f.run(30);
        UtmPoint held = f.copter.truePosition();
        f.run(30);
        return held.distance2d(f.copter.truePosition());
    }
}
