package org.mbcap.sim.copter;

/**
 * ArduPilot's square-root controller, the shape every ArduCopter position, velocity and
 * attitude loop uses to turn an error into a correction: proportional close in, then growing
 * with the square root of the error so that the correction can be undone within a bounded
 * second derivative; never more than removes the error within one step.
 */
final class SqrtController {

    private SqrtController() {
    }

    /**
     * Returns the correction for {@code error} with gain {@code p} and second-order limit
     * {@code limit} (the acceleration for a position error, the jerk for a velocity error),
     * for a step of {@code dt} s; a limit of 0 or less makes it purely proportional.
     */
    static double output(double error, double p, double limit, double dt) {
        double out;
        if (!(limit > 0)) {
            out = error * p;
        } else {
            double linear = limit / (p * p);
            if (error > linear) {
                out = Math.sqrt(2 * limit * (error - linear / 2));
            } else if (error < -linear) {
                out = -Math.sqrt(2 * limit * (-error - linear / 2));
            } else {
                out = error * p;
            }
        }
        if (dt > 0) {
            double most = Math.abs(error) / dt;
            out = Math.max(-most, Math.min(most, out));
        }
        return out;
    }

    /**
     * Returns 3.5's position-to-velocity law (AC_PosControl 3.5 {@code pos_to_rate_xy}): the
     * speed for a position error of length {@code distance} ≥ 0 with gain {@code p} and
     * acceleration {@code accel}, linear up to twice accel/(2p²) and a square root beyond.
     */
    static double leashSpeed(double distance, double p, double accel) {
        double linear = accel / (2 * p * p);
        if (distance > 2 * linear) {
            return Math.sqrt(2 * accel * (distance - linear));
        }
        return p * distance;
    }

    /**
     * Returns 3.5's leash (and stopping) length for speed {@code speed}, acceleration
     * {@code accel} and gain {@code p}: the position error at which the square-root law asks
     * for that speed, at least 1 m (AC_PosControl 3.5 {@code calc_leash_length}).
     */
    static double leash(double speed, double accel, double p) {
        double a = Math.max(accel, 0.5);
        double l = speed <= a / p ? speed / p : a / (2 * p * p) + speed * speed / (2 * a);
        return Math.max(l, 1.0);
    }
}
