package org.mbcap.sim.radio;

import org.mbcap.sim.engine.RandomStreams;

/**
 * Decides whether a frame that reached a receiver in audible range is lost for range. Only
 * {@link RangeModel#WIFI_5GHZ} draws: the audible range of the other models is exact.
 *
 * <p>By default the draw is per packet and receiver, from the receiver's own stream.
 * Differs from ArduSim, which draws once per second per pair (reference §7.4 and §12, quirk
 * 5); {@link ChannelConfig#perPairPerSecond()} restores that: the uniform number of a pair is
 * a hash of (seed, pair, second of simulated time), symmetric in the pair and free of state.
 */
final class LinkLoss {

    private static final long NANOS_PER_SECOND = 1_000_000_000L;

    private final boolean draws;
    private final boolean perPairPerSecond;
    private final long pairSeed;

    LinkLoss(ChannelConfig config, long pairSeed) {
        this.draws = config.rangeModel() == RangeModel.WIFI_5GHZ;
        this.perPairPerSecond = config.perPairPerSecond();
        this.pairSeed = pairSeed;
    }

    /** Tells whether this model ever loses a frame in audible range (only the 5 GHz fit). */
    boolean draws() {
        return draws;
    }

    /**
     * Tests whether the frame {@code from} began sending at {@code start} is lost at {@code to},
     * {@code distance} metres away.
     */
    boolean lost(Endpoint from, Endpoint to, double distance, long start) {
        if (!draws) {
            return false;
        }
        double per = Wifi5GhzFit.packetErrorRate(distance);
        double u;
        if (perPairPerSecond) {
            long lo = Math.min(from.uavId, to.uavId);
            long hi = Math.max(from.uavId, to.uavId);
            long second = Math.floorDiv(start, NANOS_PER_SECOND);
            long key = RandomStreams.mix(RandomStreams.mix(pairSeed ^ lo) ^ hi);
            u = RandomStreams.unit(RandomStreams.mix(key ^ second));
        } else {
            u = to.lossRandom.nextDouble();
        }
        // The reference keeps a pair in range if uniform >= PER (reference §7.4).
        return u < per;
    }
}
