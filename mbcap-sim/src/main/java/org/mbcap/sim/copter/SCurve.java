package org.mbcap.sim.copter;

/**
 * Plans and evaluates a jerk-limited (S-curve) motion along a straight line, the way
 * ArduCopter 4.x's WPNAV does (mavlink-notes §2.7): a ramp from rest up to the cruise speed,
 * a cruise, and a ramp back to rest at the end, each ramp with its own acceleration limit and
 * a common jerk limit. A leg too short to reach the cruise speed peaks lower. A "stop" curve
 * starts at speed and only ramps down.
 *
 * <p>Each ramp is symmetric: jerk up, constant acceleration (if the speed change is large
 * enough), jerk down, so the distance it covers is its speed change times half its duration.
 * Evaluation is in closed form, so it neither drifts nor depends on the step size.
 */
final class SCurve {

    private final Ramp up;
    private final Ramp down;
    private final double peak;
    private final double cruiseTime;
    private final double upDistance;
    private final double length;

    private SCurve(Ramp up, Ramp down, double peak, double cruiseTime, double length) {
        this.up = up;
        this.down = down;
        this.peak = peak;
        this.cruiseTime = cruiseTime;
        this.upDistance = up.dv * up.duration / 2;
        this.length = length;
    }

    /**
     * Plans a motion from rest over {@code length} [m] to rest, cruising at {@code speed},
     * ramping up with acceleration {@code accelIn} and down with {@code accelOut}, both with
     * {@code jerk}.
     */
    static SCurve plan(double length, double speed, double accelIn, double accelOut,
            double jerk) {
        if (!(length > 0) || !(speed > 0)) {
            return new SCurve(Ramp.NONE, Ramp.NONE, 0, 0, Math.max(0, length));
        }
        double peak = speed;
        if (rampDistance(speed, accelIn, jerk) + rampDistance(speed, accelOut, jerk) > length) {
            double lo = 0;
            double hi = speed;
            for (int i = 0; i < 60; i++) {
                double mid = (lo + hi) / 2;
                if (rampDistance(mid, accelIn, jerk) + rampDistance(mid, accelOut, jerk)
                        > length) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            peak = lo;
        }
        Ramp up = new Ramp(peak, accelIn, jerk);
        Ramp down = new Ramp(peak, accelOut, jerk);
        double rest = length - peak * up.duration / 2 - peak * down.duration / 2;
        double cruise = peak > 0 ? Math.max(0, rest) / peak : 0;
        return new SCurve(up, down, peak, cruise, length);
    }

    /** Plans a stop from {@code speed} with {@code accel} and {@code jerk}: a ramp down only. */
    static SCurve stop(double speed, double accel, double jerk) {
        Ramp down = new Ramp(speed, accel, jerk);
        return new SCurve(Ramp.NONE, down, speed, 0, speed * down.duration / 2);
    }

    /** Returns the distance a ramp changing speed by {@code dv} covers [m]. */
    static double rampDistance(double dv, double accel, double jerk) {
        return dv * Ramp.duration(dv, accel, jerk) / 2;
    }

    /**
     * Returns how far a ramp from rest to {@code dv} has gone at half its duration [m]: the
     * offset from the corner of two superposed ramps at mid-turn (see {@link CornerPlanner}).
     */
    static double rampMidDistance(double dv, double accel, double jerk) {
        Ramp r = new Ramp(dv, accel, jerk);
        double[] out = new double[3];
        r.evalUp(r.duration / 2, out);
        return out[0];
    }

    /** Returns the length of the motion [m]. */
    double length() {
        return length;
    }

    /** Returns the highest speed reached [m/s]. */
    double peak() {
        return peak;
    }

    /** Returns when the ramp down starts, from the start of the motion [s]. */
    double rampDownStart() {
        return up.duration + cruiseTime;
    }

    /** Returns the total duration [s]. */
    double duration() {
        return up.duration + cruiseTime + down.duration;
    }

    /**
     * Writes distance [m], speed [m/s] and acceleration [m/s²] at time {@code t} from the start
     * into {@code out[0..2]}; before 0 the motion is at its start, after the end at rest at its
     * end.
     */
    void eval(double t, double[] out) {
        if (t <= 0) {
            out[0] = 0;
            out[1] = up.duration > 0 ? 0 : peak;
            out[2] = 0;
            return;
        }
        if (t < up.duration) {
            up.evalUp(t, out);
            return;
        }
        double tc = t - up.duration;
        if (tc < cruiseTime) {
            out[0] = upDistance + peak * tc;
            out[1] = peak;
            out[2] = 0;
            return;
        }
        double td = tc - cruiseTime;
        if (td >= down.duration) {
            out[0] = length;
            out[1] = 0;
            out[2] = 0;
            return;
        }
        // The ramp down mirrors a ramp up: v = peak - v_up, s = peak·t - s_up.
        down.evalUp(td, out);
        double base = upDistance + peak * cruiseTime;
        out[0] = base + peak * td - out[0];
        out[1] = peak - out[1];
        out[2] = -out[2];
    }

    /** A symmetric jerk-limited change of speed from 0 to {@code dv}. */
    private static final class Ramp {
        static final Ramp NONE = new Ramp(0, 1, 1);

        final double dv;
        final double jerk;
        final double tj;
        final double ta;
        final double am;
        final double duration;

        Ramp(double dv, double accel, double jerk) {
            this.dv = dv;
            this.jerk = jerk;
            if (dv <= 0) {
                tj = 0;
                ta = 0;
                am = 0;
            } else if (dv >= accel * accel / jerk) {
                tj = accel / jerk;
                ta = dv / accel - accel / jerk;
                am = accel;
            } else {
                tj = Math.sqrt(dv / jerk);
                ta = 0;
                am = jerk * tj;
            }
            duration = 2 * tj + ta;
        }

        static double duration(double dv, double accel, double jerk) {
            if (dv <= 0) {
                return 0;
            }
            if (dv >= accel * accel / jerk) {
                return accel / jerk + dv / accel;
            }
            return 2 * Math.sqrt(dv / jerk);
        }

        void evalUp(double t, double[] out) {
            if (t < tj) {
                out[0] = jerk * t * t * t / 6;
                out[1] = jerk * t * t / 2;
                out[2] = jerk * t;
                return;
            }
            double v1 = jerk * tj * tj / 2;
            double s1 = jerk * tj * tj * tj / 6;
            double tau = t - tj;
            if (tau < ta) {
                out[0] = s1 + v1 * tau + am * tau * tau / 2;
                out[1] = v1 + am * tau;
                out[2] = am;
                return;
            }
            double v2 = v1 + am * ta;
            double s2 = s1 + v1 * ta + am * ta * ta / 2;
            tau = Math.min(t - tj - ta, tj);
            out[0] = s2 + v2 * tau + am * tau * tau / 2 - jerk * tau * tau * tau / 6;
            out[1] = v2 + am * tau - jerk * tau * tau / 2;
            out[2] = am - jerk * tau;
        }
    }
}
