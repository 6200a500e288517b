package org.mbcap.sim.copter;

import org.mbcap.protocol.CornerModel;

/**
 * Chooses how hard the copter swings through a "fast" waypoint, so that the corner it cuts is
 * the one MBCAP predicts with: dc = f(planned speed, turn) of paper §4.5 and reference §1.5.
 *
 * <p>The turn is two superposed ramps ({@link WaypointNavigator}): leg 1 ramps from v down to
 * rest while leg 2 ramps from rest up to v, with the same acceleration a and jerk j. Halfway
 * through, each has travelled m(v, a, j) = {@link SCurve#rampMidDistance}, so the path passes
 * the corner at 2·sin(α/2)·m. Solving that for a gives the cut dc. ArduCopter 4.x itself cuts
 * at most about WPNAV_RADIUS; the reference measured its tables on 3.5.7, whose leash
 * navigator cut far more, and the protocol's look-ahead relies on those tables (Decision 2),
 * so the model flies the measured cut. The turn then starts about dwp(v) (§1.6) before the
 * corner at 10-15 m/s; at 5 m/s the tables' dc forces an earlier start.
 */
final class CornerPlanner {

    /** Turns up to this (α, in rad) use the tables; sharper ones use the 90° value. */
    static final double TABLE_TURN_LIMIT = Math.PI / 2;
    private static final double STRAIGHT = Math.toRadians(1);

    private CornerPlanner() {
    }

    /**
     * Returns the ramp acceleration [m/s²] in [{@code minAccel}, {@code maxAccel}] for which
     * a turn of {@code turn} rad at {@code speed} m/s with jerk {@code jerk} cuts the corner by
     * {@link CornerModel#cornerDeviation}; {@code maxAccel} for a turn of under a degree.
     */
    static double blendAccel(double speed, double turn, double jerk, double minAccel,
            double maxAccel) {
        double alpha = Math.abs(turn);
        if (alpha < STRAIGHT || speed <= 0) {
            return maxAccel;
        }
        double dc = CornerModel.cornerDeviation(speed, Math.min(alpha, TABLE_TURN_LIMIT));
        double k = 2 * Math.sin(Math.min(alpha, Math.PI) / 2);
        if (k * SCurve.rampMidDistance(speed, minAccel, jerk) <= dc) {
            return minAccel;
        }
        if (k * SCurve.rampMidDistance(speed, maxAccel, jerk) >= dc) {
            return maxAccel;
        }
        double lo = minAccel;
        double hi = maxAccel;
        for (int i = 0; i < 50; i++) {
            double mid = (lo + hi) / 2;
            if (k * SCurve.rampMidDistance(speed, mid, jerk) > dc) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return (lo + hi) / 2;
    }

    /**
     * Returns the smallest acceleration in [{@code minAccel}, {@code maxAccel}] whose ramp from
     * {@code speed} to rest fits in {@code distance} [m]; {@code maxAccel} if none does.
     */
    static double accelForDistance(double speed, double jerk, double distance, double minAccel,
            double maxAccel) {
        if (SCurve.rampDistance(speed, minAccel, jerk) <= distance) {
            return minAccel;
        }
        if (SCurve.rampDistance(speed, maxAccel, jerk) > distance) {
            return maxAccel;
        }
        double lo = minAccel;
        double hi = maxAccel;
        for (int i = 0; i < 50; i++) {
            double mid = (lo + hi) / 2;
            if (SCurve.rampDistance(speed, mid, jerk) > distance) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return hi;
    }
}
