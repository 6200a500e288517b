package org.mbcap.protocol;

/**
 * How far ahead a UAV predicts its path, and with how many points (paper §4.4).
 *
 * <p>MBCAP-e ({@link Mode#EQUATION_2}) predicts the distance d = dGPS + dbrake + dreact + dcomm
 * of Eq. 2, in points {@code hop} seconds apart: N = ceil(d / (v · hop)) points after the
 * current one. MBCAP-i ({@link Mode#FIXED}) always sends the same number of points
 * (50 points, 25 s), and uses a static reaction distance where a distance is needed.
 *
 * @param mode which rule applies
 * @param fixedPointsAfterFirst points after the current one in {@link Mode#FIXED} mode
 * @param fixedDistance reaction distance in {@link Mode#FIXED} mode [m]
 */
public record LookAhead(Mode mode, int fixedPointsAfterFirst, double fixedDistance) {

    /** The two rules. */
    public enum Mode {
        /** MBCAP-e: the distance of Eq. 2, varying with speed. */
        EQUATION_2,
        /** MBCAP-i: a fixed number of points and a static distance. */
        FIXED
    }

    /** MBCAP-e's rule. */
    public static final LookAhead EQUATION_2 = new LookAhead(Mode.EQUATION_2, 0, 0);

    /** Checks the fixed mode's numbers. */
    public LookAhead {
        if (mode == null) {
            throw new IllegalArgumentException("look-ahead mode is required");
        }
        if (mode == Mode.FIXED && (fixedPointsAfterFirst < 1 || fixedDistance <= 0)) {
            throw new IllegalArgumentException("a fixed look-ahead needs points >= 1 and a "
                    + "distance > 0");
        }
    }

    /** Returns MBCAP-i's rule: {@code points} points in all, a static {@code distance} [m]. */
    public static LookAhead fixed(int points, double distance) {
        return new LookAhead(Mode.FIXED, points - 1, distance);
    }
}
