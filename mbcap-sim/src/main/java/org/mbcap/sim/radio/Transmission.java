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

    private final Channel channel;
    Endpoint sender;
    byte[] data = NO_BYTES;
    long seq;
    long start;
    long end;
    int[] receivers = new int[0];
    double[] distances = new double[0];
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

    /** Copies the first {@code count} receivers and their distances. */
    void setReceivers(int[] indices, double[] dist, int count) {
        if (receivers.length < count) {
            int size = Math.max(count, 2 * receivers.length);
            receivers = new int[size];
            distances = new double[size];
        }
        System.arraycopy(indices, 0, receivers, 0, count);
        System.arraycopy(dist, 0, distances, 0, count);
        receiverCount = count;
    }

    /** Drops the bytes, so that a recycled frame keeps no receiver's array alive. */
    void clear() {
        sender = null;
        data = NO_BYTES;
        receiverCount = 0;
    }

    @Override
    public void run(long now) {
        channel.endOfAirtime(this);
    }
}
