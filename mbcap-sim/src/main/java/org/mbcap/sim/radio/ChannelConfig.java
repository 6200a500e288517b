package org.mbcap.sim.radio;

import java.util.Objects;

/**
 * Every setting of the simulated wireless channel, with the reference's defaults (reference
 * §7.4, "Defaults" and "Range models") and 802.11a DCF timing for carrier sense. Plain fields
 * and an enum, so Jackson reads and writes it as a JSON object.
 *
 * <p>Half duplex is not a setting: a UAV never hears a frame while it transmits.
 *
 * @param rangeModel which UAVs hear a frame
 * @param fixedRange the range of {@link RangeModel#FIXED_RANGE} [m] (800; the reference
 *     requires it below 1500 m)
 * @param perPairPerSecond for {@link RangeModel#WIFI_5GHZ}: draw the loss once per pair and
 *     second of simulated time, as the reference does, instead of per packet and receiver
 *     (false). The reference's draw makes losses come in bursts of a second.
 * @param carrierSense whether a UAV waits for the medium to be idle before sending (true)
 * @param collisionDetection whether frames overlapping in time at a receiver are both lost
 *     (true; no capture effect)
 * @param receiveBufferBytes a UAV's receive buffer (163840 B, the Raspberry Pi 3 B+ UDP
 *     default the reference uses)
 * @param difsNanos DCF interframe space: the medium must be idle this long before a UAV sends
 *     or counts down its backoff [ns] (34 µs = SIFS 16 µs + 2 slots, 802.11a)
 * @param slotNanos the backoff slot [ns] (9 µs, 802.11a)
 * @param contentionWindow the backoff is uniform in 0..contentionWindow slots (CWmin 15,
 *     802.11a; broadcasts are never acknowledged, so the window never grows)
 * @param positionRefreshNanos positions are read again and the spatial index rebuilt at most
 *     this often [ns] (100 ms; the reference recomputes its in-range matrix every 1000 ms)
 */
public record ChannelConfig(
        RangeModel rangeModel,
        double fixedRange,
        boolean perPairPerSecond,
        boolean carrierSense,
        boolean collisionDetection,
        int receiveBufferBytes,
        long difsNanos,
        long slotNanos,
        int contentionWindow,
        long positionRefreshNanos) {

    /** The reference's fixed range [m]. */
    public static final double DEFAULT_FIXED_RANGE = 800;
    /** The fixed range must stay below this [m] (reference §7.4). */
    public static final double MAX_FIXED_RANGE = 1500;
    /** The reference's receive buffer [B]. */
    public static final int DEFAULT_RECEIVE_BUFFER_BYTES = 163_840;

    private static final ChannelConfig DEFAULTS = new ChannelConfig(RangeModel.FIXED_RANGE,
            DEFAULT_FIXED_RANGE, false, true, true, DEFAULT_RECEIVE_BUFFER_BYTES, 34_000, 9_000,
            15, 100_000_000);

    /** Checks every setting. */
    public ChannelConfig {
        Objects.requireNonNull(rangeModel, "rangeModel");
        if (!(fixedRange > 0 && fixedRange < MAX_FIXED_RANGE)) {
            throw new IllegalArgumentException("fixedRange must be in (0, " + MAX_FIXED_RANGE
                    + ") m: " + fixedRange);
        }
        if (receiveBufferBytes <= 0) {
            throw new IllegalArgumentException("receiveBufferBytes must be > 0: "
                    + receiveBufferBytes);
        }
        if (difsNanos < 0) {
            throw new IllegalArgumentException("difsNanos must be >= 0: " + difsNanos);
        }
        if (slotNanos <= 0) {
            throw new IllegalArgumentException("slotNanos must be > 0: " + slotNanos);
        }
        if (contentionWindow < 0 || contentionWindow > 1023) {
            throw new IllegalArgumentException("contentionWindow must be 0..1023 slots: "
                    + contentionWindow);
        }
        if (positionRefreshNanos <= 0) {
            throw new IllegalArgumentException("positionRefreshNanos must be > 0: "
                    + positionRefreshNanos);
        }
    }

    /**
     * Returns the reference's defaults: fixed range 800 m, carrier sensing and collision
     * detection on, a 163840-byte buffer, with 802.11a DCF timing.
     */
    public static ChannelConfig defaults() {
        return DEFAULTS;
    }

    /** Returns the distance within which a frame blocks carrier sense and collides [m]. */
    public double audibleRange() {
        return rangeModel.audibleRange(fixedRange);
    }

    /** Returns this configuration with {@code model} as the range model. */
    public ChannelConfig withRangeModel(RangeModel model) {
        return new ChannelConfig(model, fixedRange, perPairPerSecond, carrierSense,
                collisionDetection, receiveBufferBytes, difsNanos, slotNanos, contentionWindow,
                positionRefreshNanos);
    }

    /** Returns this configuration with the fixed range model at {@code range} metres. */
    public ChannelConfig withFixedRange(double range) {
        return new ChannelConfig(RangeModel.FIXED_RANGE, range, perPairPerSecond, carrierSense,
                collisionDetection, receiveBufferBytes, difsNanos, slotNanos, contentionWindow,
                positionRefreshNanos);
    }

    /** Returns this configuration with the 5 GHz loss drawn per pair and second, or not. */
    public ChannelConfig withPerPairPerSecond(boolean on) {
        return new ChannelConfig(rangeModel, fixedRange, on, carrierSense, collisionDetection,
                receiveBufferBytes, difsNanos, slotNanos, contentionWindow,
                positionRefreshNanos);
    }

    /** Returns this configuration with carrier sensing on or off. */
    public ChannelConfig withCarrierSense(boolean on) {
        return new ChannelConfig(rangeModel, fixedRange, perPairPerSecond, on,
                collisionDetection, receiveBufferBytes, difsNanos, slotNanos, contentionWindow,
                positionRefreshNanos);
    }

    /** Returns this configuration with collision detection on or off. */
    public ChannelConfig withCollisionDetection(boolean on) {
        return new ChannelConfig(rangeModel, fixedRange, perPairPerSecond, carrierSense, on,
                receiveBufferBytes, difsNanos, slotNanos, contentionWindow,
                positionRefreshNanos);
    }

    /** Returns this configuration with a receive buffer of {@code bytes}. */
    public ChannelConfig withReceiveBufferBytes(int bytes) {
        return new ChannelConfig(rangeModel, fixedRange, perPairPerSecond, carrierSense,
                collisionDetection, bytes, difsNanos, slotNanos, contentionWindow,
                positionRefreshNanos);
    }

    /** Returns this configuration with positions read at most every {@code nanos}. */
    public ChannelConfig withPositionRefreshNanos(long nanos) {
        return new ChannelConfig(rangeModel, fixedRange, perPairPerSecond, carrierSense,
                collisionDetection, receiveBufferBytes, difsNanos, slotNanos, contentionWindow,
                nanos);
    }
}
