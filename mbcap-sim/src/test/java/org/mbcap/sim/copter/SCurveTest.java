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
        SCurve s = SCurve.plan(500, 10, 2.5, 2.5, 1);
        double[] out = new double[3];
        s.eval(s.duration() / 2, out);
        assertThat(out[1]).isEqualTo(10.0);
        assertThat(out[2]).isZero();
        s.eval(s.duration() + 1, out);
        assertThat(out[0]).isEqualTo(500.0);
        assertThat(out[1]).isZero();
        // Ramp 0 -> 10 m/s at 2.5 m/s² and 1 m/s³: 2.5 + 4 s, over 32.5 m (mavlink-notes §2.7).
        assertThat(s.rampDownStart()).isCloseTo(s.duration() - 6.5, within(1e-9));
        assertThat(SCurve.rampDistance(10, 2.5, 1)).isCloseTo(32.5, within(1e-9));
    }

    @Test
    void shortLegPeaksBelowTheCruiseSpeed() {
        SCurve s = SCurve.plan(10, 10, 2.5, 2.5, 1);
        assertThat(s.peak()).isLessThan(10).isGreaterThan(1);
        double[] out = new double[3];
        s.eval(s.duration(), out);
        assertThat(out[0]).isCloseTo(10, within(1e-6));
    }

    @Test
    void stopCurveStartsAtSpeedAndCoversTheRampDistance() {
        SCurve s = SCurve.stop(6, 2.5, 1);
        double[] out = new double[3];
        s.eval(0, out);
        assertThat(out[1]).isEqualTo(6.0);
        s.eval(s.duration(), out);
        assertThat(out[0]).isCloseTo(SCurve.rampDistance(6, 2.5, 1), within(1e-9));
        assertThat(out[1]).isZero();
    }

    @Property(tries = 300)
    void staysWithinSpeedAccelerationAndJerkAndIsContinuous(
            @ForAll @DoubleRange(min = 0.5, max = 3000) double length,
            @ForAll @DoubleRange(min = 0.5, max = 15) double speed,
            @ForAll @DoubleRange(min = 0.1, max = 5) double accelIn,
            @ForAll @DoubleRange(min = 0.1, max = 5) double accelOut,
            @ForAll @DoubleRange(min = 0.2, max = 5) double jerk) {
        SCurve s = SCurve.plan(length, speed, accelIn, accelOut, jerk);
        double[] out = new double[3];
        double dt = s.duration() / 2000;
        double prevS = 0;
        double prevV = 0;
        double prevA = 0;
        double maxAccel = Math.max(accelIn, accelOut);
        for (int i = 1; i <= 2000; i++) {
            s.eval(i * dt, out);
            assertThat(out[0]).isGreaterThanOrEqualTo(prevS - 1e-9);
            assertThat(out[1]).isBetween(-1e-9, speed + 1e-9);
            assertThat(Math.abs(out[2])).isLessThanOrEqualTo(maxAccel + 1e-9);
            assertThat(Math.abs(out[2] - prevA)).isLessThanOrEqualTo(jerk * dt * 1.001 + 1e-9);
            assertThat(Math.abs(out[1] - prevV)).isLessThanOrEqualTo(maxAccel * dt + 1e-9);
            prevS = out[0];
            prevV = out[1];
            prevA = out[2];
        }
        assertThat(prevS).isCloseTo(length, within(1e-6 * Math.max(1, length)));
        assertThat(prevV).isCloseTo(0, within(1e-9));
    }
}
