package org.mbcap.sim.radio;

/**
 * The channel's counters, for one UAV or the whole run (reference §7.4, "Statistics"). Sender
 * counters ({@code sent}, {@code waitedForOwnFrame}, {@code deferred}, {@code airtimeNanos})
 * count the UAV's own frames; receiver counters (the losses and {@code received}) count the
 * copies addressed to the UAV, one per frame of every other UAV whose airtime has ended. For
 * the whole run every counter is the sum over the UAVs, so {@link #offered()} is the
 * reference's "potentially received" (frames × (n − 1)).
 *
 * <p>A copy is counted once, under the first reason that applies, in the reference's order:
 * out of range, receiver sending, collision, buffer full.
 *
 * @param sent frames handed to the channel
 * @param waitedForOwnFrame frames that queued behind the sender's own frame
 * @param deferred frames that found the medium busy and waited (carrier sense)
 * @param lostOutOfRange copies lost for range (fixed range, or the 5 GHz PER draw)
 * @param lostWhileSending copies lost because the receiver transmitted during the frame
 * @param lostToCollision copies lost because another audible frame overlapped them
 * @param lostBufferFull copies lost because the receive buffer had no room
 * @param received copies handed to the receiver
 * @param airtimeNanos airtime of the frames that went on the air [ns]
 * @param elapsedNanos simulated time covered: since the channel was built, or since the UAV
 *     attached [ns]
 */
public record ChannelStats(
        long sent,
        long waitedForOwnFrame,
        long deferred,
        long lostOutOfRange,
        long lostWhileSending,
        long lostToCollision,
        long lostBufferFull,
        long received,
        long airtimeNanos,
        long elapsedNanos) {

    /** Checks that no counter is negative. */
    public ChannelStats {
        if (sent < 0 || waitedForOwnFrame < 0 || deferred < 0 || lostOutOfRange < 0
                || lostWhileSending < 0 || lostToCollision < 0 || lostBufferFull < 0
                || received < 0 || airtimeNanos < 0 || elapsedNanos < 0) {
            throw new IllegalArgumentException("counters must be >= 0");
        }
    }

    /** Returns the copies that were decided, received or lost. */
    public long offered() {
        return lostOutOfRange + lostWhileSending + lostToCollision + lostBufferFull + received;
    }

    /** Returns received / offered, or 0 if nothing was offered. */
    public double deliveryRatio() {
        long offered = offered();
        return offered == 0 ? 0.0 : (double) received / offered;
    }

    /**
     * Returns received / (offered − lost out of range): the share of copies that range allowed
     * and the medium delivered, or 0 if none was in range.
     */
    public double inRangeDeliveryRatio() {
        long inRange = offered() - lostOutOfRange;
        return inRange == 0 ? 0.0 : (double) received / inRange;
    }

    /**
     * Returns the airtime sent per unit of time, airtimeNanos / elapsedNanos, or 0 if no time
     * passed. For the whole run this is the offered load; with spatial reuse it exceeds 1.
     */
    public double airtimeUtilisation() {
        return elapsedNanos == 0 ? 0.0 : (double) airtimeNanos / elapsedNanos;
    }

    /** Returns the counter-wise sum of this and {@code other}, keeping the longer elapsed time. */
    public ChannelStats plus(ChannelStats other) {
        return new ChannelStats(sent + other.sent, waitedForOwnFrame + other.waitedForOwnFrame,
                deferred + other.deferred, lostOutOfRange + other.lostOutOfRange,
                lostWhileSending + other.lostWhileSending,
                lostToCollision + other.lostToCollision, lostBufferFull + other.lostBufferFull,
                received + other.received, airtimeNanos + other.airtimeNanos,
                Math.max(elapsedNanos, other.elapsedNanos));
    }
}
