package org.mbcap.protocol;

/**
 * Tells how far ArduCopter's path strays from a mission corner and how early it starts to
 * turn: the dc = f(s, α) of paper §4.5 (Fig. 10) and the waypoint threshold dwp, as the
 * reference fits them (reference §1.5, §1.6). Both take the planned speed of the UAV that
 * flies the corner.
 */
public final class CornerModel {

    /** Rows [turn angle α (rad), c0, c1, c2]: d = c0 + c1 v + c2 v² (table S). */
    private static final double[][] BY_SPEED = {
        {0, 0, 0, 0},
        {0.37783, 0.06666666666666, -0.0085714285714262, 0.059047619047619},
        {0.74388, 0.16428571428571, -0.06, 0.112},
        {1.13956, 0.17857142857144, -0.09571428571429, 0.148},
        {1.27618, 0.2190476190476, -0.10428571428571, 0.15180952380952},
    };

    /** Rows [speed v (m/s), c0, c1, c2]: d = c0 + c1 α + c2 α² (table A). */
    private static final double[][] BY_ANGLE = {
        {0, 0, 0, 0},
        {2.5, -0.0041484183177452, 1.6173509925798, -0.60732719765111},
        {5, -0.028184494059779, 4.7381059350027, 1.3302321210998},
        {7.5, -0.030910306099195, 10.557940446505, -3.3652974603568},
        {10, -0.093797386913902, 18.318356442452, -5.5283946551365},
        {12.5, -0.16173390395179, 28.802004999439, -8.4664805885628},
        {15, -0.23662178632741, 42.085324900865, -12.306741240534},
    };

    private CornerModel() {
    }

    /**
     * Returns dc, the largest distance between the flown curve and the mission's corner [m],
     * for planned speed {@code speed} [m/s] and turn {@code turnAngle} [rad] (sign ignored):
     * the larger of the speed-table and angle-table estimates (reference §1.5).
     */
    public static double cornerDeviation(double speed, double turnAngle) {
        double alpha = Math.abs(turnAngle);
        return Math.max(lookup(BY_SPEED, alpha, speed), lookup(BY_ANGLE, speed, alpha));
    }

    /**
     * Returns dwp, how far before a waypoint the autopilot starts turning [m], at planned
     * speed {@code speed} [m/s] (reference §1.6).
     */
    public static double waypointThreshold(double speed) {
        return 0.61904761904762 - 0.44142857142857 * speed + 0.49466666666666667 * speed * speed;
    }

    /**
     * Blends the two rows around {@code key} linearly and evaluates their polynomials at
     * {@code x}: prev is the last row (from 1) whose key is strictly below {@code key}, or 0;
     * past the last row, that row is extrapolated without clamping (as the reference does).
     */
    private static double lookup(double[][] table, double key, double x) {
        int prev = 0;
        for (int i = 1; i < table.length; i++) {
            if (table[i][0] < key) {
                prev = i;
            }
        }
        if (prev == table.length - 1) {
            return poly(table[prev], x);
        }
        int next = prev + 1;
        double w = (key - table[prev][0]) / (table[next][0] - table[prev][0]);
        return (1 - w) * poly(table[prev], x) + w * poly(table[next], x);
    }

    private static double poly(double[] row, double x) {
        return row[1] + row[2] * x + row[3] * x * x;
    }
}
