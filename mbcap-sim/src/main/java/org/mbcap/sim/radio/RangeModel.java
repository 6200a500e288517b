package org.mbcap.sim.radio;

/**
 * Tells which UAVs hear a frame (reference §7.4, "Range models"; distances are horizontal, in
 * the run's UTM plane, as the reference's).
 */
public enum RangeModel {
    /** Every UAV hears every other at any distance (the reference's NONE). */
    UNRESTRICTED,
    /** Every UAV within the fixed range hears the frame, inclusive; none beyond hears it. */
    FIXED_RANGE,
    /**
     * The 802.11a 5 GHz fit ({@link Wifi5GhzFit}): a frame from {@code d} metres away is lost
     * with probability PER(d), drawn per packet and receiver (or per pair and second, as the
     * reference, if {@link ChannelConfig#perPairPerSecond()}).
     */
    WIFI_5GHZ;

    /**
     * Returns the distance within which a frame is energy on the air at a receiver, so it
     * blocks carrier sense and collides there [m]: infinite, the fixed range, or where PER
     * reaches 1.
     */
    public double audibleRange(double fixedRange) {
        return switch (this) {
            case UNRESTRICTED -> Double.POSITIVE_INFINITY;
            case FIXED_RANGE -> fixedRange;
            case WIFI_5GHZ -> Wifi5GhzFit.RANGE;
        };
    }

    /**
     * Returns the probability that a frame sent {@code distance} metres away is lost for want
     * of range (before half duplex, collisions and buffers are considered).
     */
    public double lossProbability(double distance, double fixedRange) {
        return switch (this) {
            case UNRESTRICTED -> 0.0;
            case FIXED_RANGE -> distance <= fixedRange ? 0.0 : 1.0;
            case WIFI_5GHZ -> Wifi5GhzFit.packetErrorRate(distance);
        };
    }
}
