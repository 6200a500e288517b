package org.mbcap.sim.copter;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.junit.jupiter.api.Test;

class SCurveTest {

    @Test
    void longLegCruisesAtSpeedAndEndsAtRestAtItsLength() {
        SCurve s = SCurve.plan(500, 0, 10, 2.5, 1, 0);
        double[] out = new double[3];
        s.eval(s.duration() / 2, out);
        assertThat(out[1]).isEqualTo(10.0);
        assertThat(out[2]).isZero();
        s.eval(s.duration() + 1, out);
        assertThat(out[0]).isEqualTo(500.0);
        assertThat(out[1]).isZero();
        // Constant jerk, 0 -> 10 m/s at 2.5 m/s² and 1 m/s³: 2.5 + 4 s (mavlink-notes §2.7).
        assertThat(s.accelEnd()).isCloseTo(6.5, within(1e-9));
        assertThat(s.decelStart()).isCloseTo(s.duration() - 6.5, within(1e-9));
    }

    @Test
    void jerkOnsetLengthensEachRampByItsDuration() {
        // Raised-cosine jerk edges of 0.3 s (2 x ATC_INPUT_TC): each ramp takes tj longer.
        SCurve s = SCurve.plan(500, 0, 10, 2.5, 1, 0.3);
        assertThat(s.accelEnd()).isCloseTo(6.8, within(1e-9));
        double[] out = new double[3];
        s.eval(s.accelEnd(), out);
        assertThat(out[1]).isCloseTo(10, within(1e-9));
        assertThat(out[0]).isCloseTo(34, within(1e-9));
    }

    @Test
    void shortLegPeaksBelowTheCruiseSpeed() {
        SCurve s = SCurve.plan(10, 0, 10, 2.5, 1, 0.3);
        assertThat(s.peak()).isLessThan(10).isGreaterThan(1);
        double[] out = new double[3];
        s.eval(s.duration(), out);
        assertThat(out[0]).isCloseTo(10, within(1e-6));
    }

    @Test
    void aLegEnteredAtSpeedStartsAtThatSpeed() {
        SCurve s = SCurve.plan(400, 6, 10, 2.5, 1, 0.3);
        double[] out = new double[3];
        s.eval(0, out);
        assertThat(out[1]).isEqualTo(6.0);
        s.eval(s.accelEnd(), out);
        assertThat(out[1]).isCloseTo(10, within(1e-9));
        s.eval(s.duration(), out);
        assertThat(out[0]).isCloseTo(400, within(1e-6));
    }

    @Property(tries = 300)
    void staysWithinSpeedAccelerationAndJerkAndIsContinuous(
            @ForAll @DoubleRange(min = 0.5, max = 3000) double length,
            @ForAll @DoubleRange(min = 0.5, max = 15) double speed,
            @ForAll @DoubleRange(min = 0.1, max = 5) double accel,
            @ForAll @DoubleRange(min = 0.2, max = 5) double jerk,
            @ForAll @DoubleRange(min = 0, max = 0.5) double tj) {
        SCurve s = SCurve.plan(length, 0, speed, accel, jerk, tj);
        double[] out = new double[3];
        double dt = s.duration() / 2000;
        double prevS = 0;
        double prevV = 0;
        double prevA = 0;
        for (int i = 1; i <= 2000; i++) {
            s.eval(i * dt, out);
            assertThat(out[0]).isGreaterThanOrEqualTo(prevS - 1e-9);
            assertThat(out[1]).isBetween(-1e-9, speed + 1e-9);
            assertThat(Math.abs(out[2])).isLessThanOrEqualTo(accel + 1e-9);
            assertThat(Math.abs(out[2] - prevA)).isLessThanOrEqualTo(jerk * dt * 1.001 + 1e-9);
            assertThat(Math.abs(out[1] - prevV)).isLessThanOrEqualTo(accel * dt + 1e-9);
            prevS = out[0];
            prevV = out[1];
            prevA = out[2];
        }
        assertThat(prevS).isCloseTo(length, within(1e-6 * Math.max(1, length)));
        assertThat(prevV).isCloseTo(0, within(1e-9));
    }
}
