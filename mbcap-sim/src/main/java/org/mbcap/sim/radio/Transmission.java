package org.mbcap.sim.radio;

import org.mbcap.sim.engine.EventScheduler;

/**
 * One frame from queueing to the end of its airtime: its bytes (one copy, shared by every
 * receiver), its time on the air and the receivers that were in audible range when it began.
 * It is its own end-of-airtime event, and the channel recycles it afterwards, so a frame costs
 * no object per receiver.
 */
final class Transmission implements EventScheduler.Task {

    private static final byte[] NO_BYTES = new byte[0];
    private static final int[] NO_RECEIVERS = new int[0];
    private static final double[] NO_DISTANCES = new double[0];

    private final Channel channel;
    Endpoint sender;
    byte[] data = NO_BYTES;
    long seq;
    long start;
    long end;
    int[] receivers = NO_RECEIVERS;
    double[] distances = NO_DISTANCES;
    int receiverCount;

    Transmission(Channel channel) {
        this.channel = channel;
    }

    /** Prepares a recycled frame for new bytes. */
    void load(Endpoint from, byte[] copy) {
        sender = from;
        data = copy;
        receiverCount = 0;
    }

    /**
     * Takes the first {@code count} receivers and their distances: the sender's neighbour
     * cache, shared rather than copied, since the channel leaves a sender's cache alone while
     * its frame is on the air (the next query is for its next frame).
     */
    void setReceivers(int[] indices, double[] dist, int count) {
        receivers = indices;
        distances = dist;
        receiverCount = count;
    }

    /** Drops the bytes, so that a recycled frame keeps no receiver's array alive. */
    void clear() {
        sender = null;
        data = NO_BYTES;
        receivers = NO_RECEIVERS;
        distances = NO_DISTANCES;
        receiverCount = 0;
    }

    @Override
    public void run(long now) {
        channel.endOfAirtime(this);
    }
}
