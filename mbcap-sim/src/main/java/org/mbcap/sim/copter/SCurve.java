package org.mbcap.sim.copter;

/**
 * A jerk- and snap-limited motion along a straight line, the way ArduCopter 4.x's S-curves
 * move a waypoint target: from a start speed to the cruise speed, a cruise, and a ramp to rest
 * at the end. Each ramp raises the acceleration with a constant jerk whose onset and end are
 * raised cosines of duration {@code tj} (4.x shapes jerk so, with tj = 2·ATC_INPUT_TC), holds
 * the acceleration limit if the speed change is large enough, and lowers it again the same way.
 * A leg too short for its cruise speed peaks lower. Evaluation is in closed form, so it neither
 * drifts nor depends on the step size.
 */
final class SCurve {

    private final Ramp first;
    private final Ramp last;
    private final double start;
    private final double peak;
    private final double cruiseTime;
    private final double firstDistance;
    private final double length;

    private SCurve(double start, Ramp first, double peak, double cruiseTime, Ramp last,
            double length) {
        this.start = start;
        this.first = first;
        this.peak = peak;
        this.cruiseTime = cruiseTime;
        this.last = last;
        this.length = length;
        this.firstDistance = distance(start, peak, first);
    }

    /**
     * Plans a motion over {@code length} [m] starting at speed {@code start}, cruising at
     * {@code speed} and ending at rest, with acceleration {@code accel}, jerk {@code jerk} and
     * jerk onset {@code tj} [s].
     */
    static SCurve plan(double length, double start, double speed, double accel, double jerk,
            double tj) {
        if (!(length > 0) || !(speed > 0)) {
            return new SCurve(0, Ramp.NONE, 0, 0, Ramp.NONE, Math.max(0, length));
        }
        double v0 = Math.max(0, start);
        double peak = speed;
        if (need(v0, peak, accel, jerk, tj) > length) {
            double lo = 0;
            double hi = peak;
            if (need(v0, lo, accel, jerk, tj) > length) {
                peak = lo;
            } else {
                for (int i = 0; i < 50; i++) {
                    double mid = (lo + hi) / 2;
                    if (need(v0, mid, accel, jerk, tj) > length) {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                peak = lo;
            }
        }
        Ramp first = new Ramp(Math.abs(peak - v0), accel, jerk, tj);
        Ramp last = new Ramp(peak, accel, jerk, tj);
        double rest = length - distance(v0, peak, first) - peak * last.duration / 2;
        double cruise = peak > 0 ? Math.max(0, rest) / peak : 0;
        return new SCurve(v0, first, peak, cruise, last, length);
    }

    private static double need(double v0, double peak, double accel, double jerk, double tj) {
        return distance(v0, peak, new Ramp(Math.abs(peak - v0), accel, jerk, tj))
                + peak * new Ramp(peak, accel, jerk, tj).duration / 2;
    }

    /** The distance a speed change from v0 to v1 over ramp r covers (mean speed × time). */
    private static double distance(double v0, double v1, Ramp r) {
        return (v0 + v1) / 2 * r.duration;
    }

    /** Returns the length of the motion [m]. */
    double length() {
        return length;
    }

    /** Returns the cruise speed, or the highest reached [m/s]. */
    double peak() {
        return peak;
    }

    /** Returns when the first ramp ends [s]. */
    double accelEnd() {
        return first.duration;
    }

    /** Returns when the ramp to rest starts [s]. */
    double decelStart() {
        return first.duration + cruiseTime;
    }

    /** Returns the total duration [s]. */
    double duration() {
        return first.duration + cruiseTime + last.duration;
    }

    /**
     * Writes distance [m], speed [m/s] and acceleration [m/s²] at time {@code t} into {@code
     * out[0..2]}; before 0 the motion is at its start, after the end at rest at its end.
     */
    void eval(double t, double[] out) {
        if (t <= 0) {
            out[0] = 0;
            out[1] = start;
            out[2] = 0;
            return;
        }
        if (t < first.duration) {
            first.eval(t, out);
            double sign = peak >= start ? 1 : -1;
            out[0] = start * t + sign * out[0];
            out[1] = start + sign * out[1];
            out[2] = sign * out[2];
            return;
        }
        double tc = t - first.duration;
        if (tc < cruiseTime) {
            out[0] = firstDistance + peak * tc;
            out[1] = peak;
            out[2] = 0;
            return;
        }
        double td = tc - cruiseTime;
        if (td >= last.duration) {
            out[0] = length;
            out[1] = 0;
            out[2] = 0;
            return;
        }
        last.eval(td, out);
        double base = firstDistance + peak * cruiseTime;
        out[0] = base + peak * td - out[0];
        out[1] = peak - out[1];
        out[2] = -out[2];
    }

    /**
     * A change of speed from 0 to {@code dv}: jerk J rises over tj as a raised cosine, holds, and
     * falls over tj, so the acceleration climbs to its peak; the peak holds while needed; then
     * the same in reverse. The peak is the acceleration limit, or less for a small dv.
     */
    static final class Ramp {
        static final Ramp NONE = new Ramp(0, 1, 1, 0);

        private final double[] segStart = new double[7];
        private final double[] segLength = new double[7];
        private final double[] segJerk = new double[7];
        private final boolean[] segCosine = new boolean[7];
        private final boolean[] segRising = new boolean[7];
        private final double[] a0 = new double[7];
        private final double[] v0 = new double[7];
        private final double[] p0 = new double[7];
        private final int count;
        final double duration;
        final double dv;

        Ramp(double dv, double accel, double jerk, double tj) {
            this.dv = dv;
            if (!(dv > 0)) {
                count = 0;
                duration = 0;
                return;
            }
            double j = jerk;
            double t2;
            double t4 = 0;
            double edge = tj;
            if (edge <= 0) {
                // Constant jerk: peak a with dv = a²/j (+ a·t4).
                double a = Math.min(accel, Math.sqrt(dv * j));
                t2 = a / j;
                t4 = dv / a - a / j;
            } else {
                double a;
                if (dv < 2 * j * edge * edge) {
                    j = dv / (2 * edge * edge);
                    t2 = 0;
                    a = j * edge;
                } else {
                    // a = j (tj + t2) and dv = a (2 tj + t2).
                    t2 = (-3 * edge + Math.sqrt(edge * edge + 4 * dv / j)) / 2;
                    a = j * (edge + t2);
                }
                if (a > accel) {
                    // Acceleration-limited: reach the limit, hold it, come back.
                    j = jerk;
                    t2 = accel / j - edge;
                    if (t2 < 0) {
                        j = accel / edge;
                        t2 = 0;
                    }
                    t4 = (dv - accel * (2 * edge + t2)) / accel;
                }
            }
            int n = 0;
            double time = 0;
            double a = 0;
            double v = 0;
            double p = 0;
            double[] state = new double[3];
            double[][] plan = {
                {edge, j, 1, 1}, {t2, j, 0, 0}, {edge, j, 1, 0}, {Math.max(0, t4), 0, 0, 0},
                {edge, -j, 1, 1}, {t2, -j, 0, 0}, {edge, -j, 1, 0}};
            for (double[] seg : plan) {
                if (!(seg[0] > 0)) {
                    continue;
                }
                segStart[n] = time;
                segLength[n] = seg[0];
                segJerk[n] = seg[1];
                segCosine[n] = seg[2] > 0;
                segRising[n] = seg[3] > 0;
                a0[n] = a;
                v0[n] = v;
                p0[n] = p;
                segment(n, seg[0], state);
                a = state[2];
                v = state[1];
                p = state[0];
                time += seg[0];
                n++;
            }
            count = n;
            duration = time;
        }

        /** Writes distance, speed and acceleration at time t (0 ≤ t ≤ duration) into out. */
        void eval(double t, double[] out) {
            if (count == 0 || t <= 0) {
                out[0] = 0;
                out[1] = 0;
                out[2] = 0;
                return;
            }
            if (t >= duration) {
                out[0] = dv * duration / 2;
                out[1] = dv;
                out[2] = 0;
                return;
            }
            int k = count - 1;
            while (k > 0 && segStart[k] > t) {
                k--;
            }
            segment(k, t - segStart[k], out);
        }

        /** Integrates segment k for tau s from its start state: out = {pos, vel, accel}. */
        private void segment(int k, double tau, double[] out) {
            double j = segJerk[k];
            double a = a0[k];
            double v = v0[k];
            double p = p0[k];
            if (!segCosine[k]) {
                out[2] = a + j * tau;
                out[1] = v + a * tau + j * tau * tau / 2;
                out[0] = p + v * tau + a * tau * tau / 2 + j * tau * tau * tau / 6;
                return;
            }
            // Jerk J/2·(1 − cos βτ) while rising, J/2·(1 + cos βτ) while falling.
            double b = Math.PI / segLength[k];
            double s = Math.sin(b * tau);
            double c = Math.cos(b * tau);
            double sign = segRising[k] ? -1 : 1;
            double h = j / 2;
            out[2] = a + h * (tau + sign * s / b);
            out[1] = v + a * tau + h * (tau * tau / 2 + sign * (1 - c) / (b * b));
            out[0] = p + v * tau + a * tau * tau / 2
                    + h * (tau * tau * tau / 6 + sign * (tau / (b * b) - s / (b * b * b)));
        }
    }
}
