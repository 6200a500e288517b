package org.mbcap.protocol;

/**
 * Smooths the ground acceleration derived from successive speed samples: paper Eq. 1 as the
 * reference implements it (reference §1.7).
 *
 * <ul>
 *   <li>|a_raw| &gt; 5 m/s²: the output is ±5 (not blended);
 *   <li>|a_raw| &lt; 0.2 m/s²: the output is exactly 0, which also clears the memory (the
 *       paper writes 0.1; the reference uses 0.2);
 *   <li>otherwise a = 0.2 a_raw + 0.8 a_prev (the paper's "α·a − (1 − α)·a" is a typo).
 * </ul>
 *
 * <p>Not thread-safe; one instance per UAV, fed by one owner.
 */
public final class AccelerationFilter {

    /** Blend weight of the newest sample (paper Eq. 1, α = 0.2). */
    public static final double ALPHA = 0.2;
    /** Below this |a_raw| the filter outputs 0 [m/s²]. */
    public static final double MIN_ACCELERATION = 0.2;
    /** Above this |a_raw| the filter saturates [m/s²]. */
    public static final double MAX_ACCELERATION = 5.0;

    private double filtered;
    private double lastSpeed;
    private long lastTimeNanos;
    private boolean primed;

    /**
     * Feeds the ground speed {@code speed} [m/s] sampled at {@code timeNanos} and returns the
     * filtered acceleration [m/s²]. The first sample, and a sample not newer than the last,
     * return the current value unchanged (0 at first).
     */
    public double update(double speed, long timeNanos) {
        if (!primed) {
            primed = true;
            lastSpeed = speed;
            lastTimeNanos = timeNanos;
            return filtered;
        }
        long dt = timeNanos - lastTimeNanos;
        if (dt <= 0) {
            return filtered;
        }
        double raw = (speed - lastSpeed) / (dt * 1e-9);
        lastSpeed = speed;
        lastTimeNanos = timeNanos;
        filtered = filter(raw, filtered);
        return filtered;
    }

    /** Returns the current filtered acceleration [m/s²]. */
    public double value() {
        return filtered;
    }

    /** Applies one step of Eq. 1 to raw acceleration {@code raw} with memory {@code prev}. */
    static double filter(double raw, double prev) {
        if (raw > MAX_ACCELERATION) {
            return MAX_ACCELERATION;
        }
        if (raw < -MAX_ACCELERATION) {
            return -MAX_ACCELERATION;
        }
        if (Math.abs(raw) < MIN_ACCELERATION) {
            return 0.0;
        }
        return ALPHA * raw + (1 - ALPHA) * prev;
    }
}
