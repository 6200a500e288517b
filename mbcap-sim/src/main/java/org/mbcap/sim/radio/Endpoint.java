package org.mbcap.sim.radio;

import java.util.ArrayDeque;
import java.util.function.Supplier;
import java.util.random.RandomGenerator;
import org.mbcap.geo.UtmPoint;
import org.mbcap.net.Radio;
import org.mbcap.sim.engine.RandomStreams;
import org.mbcap.sim.engine.Cancellable;
import org.mbcap.sim.engine.EventScheduler;

/**
 * One UAV's radio on a {@link Channel}: what its Beaconing task broadcasts through, and the
 * UAV's share of the channel's state (its own frames, what it hears, its counters). Obtain one
 * with {@link Channel#attach}. Single-threaded, like the scheduler.
 */
public final class Endpoint implements Radio {

    /** Where the UAV stands in sending its head-of-line frame. */
    enum Access {
        /** Nothing to send. */
        IDLE,
        /** Waiting for the medium: deferring or counting down a backoff. */
        CONTENDING,
        /** A frame is on the air. */
        SENDING
    }

    /** A time before any event; far from Long.MIN_VALUE so that adding a delay cannot wrap. */
    static final long NEVER = Long.MIN_VALUE / 4;
    /** No frame: frame sequence numbers start at 1. */
    static final long NO_FRAME = 0;

    private final Channel channel;
    final int index;
    final long uavId;
    final Supplier<UtmPoint> position;
    final RandomGenerator backoffRandom;
    final RandomGenerator lossRandom;
    final ArrayDeque<Transmission> queue = new ArrayDeque<>();
    final EventScheduler.Task accessTask;
    final long attachedAt;
    final long framesEndedAtAttach;

    // Medium access (CarrierSense): remaining backoff, when it counts down, when it ends.
    Access access = Access.IDLE;
    int slotsLeft;
    long busyUntil = NEVER;
    long countdownStart = NEVER;
    long accessAt = NEVER;
    Cancellable accessEvent = () -> { };

    // What the channel's per-receiver loops read (own frames' times, reception, the received
    // count) lives in Channel's hot array, one line per UAV, not here.

    // Neighbours in audible range, cached per position snapshot.
    int[] neighbours = new int[0];
    double[] distances = new double[0];
    int neighbourCount;
    long neighbourEpoch = -1;

    long sent;
    long waitedForOwnFrame;
    long deferred;
    long airtimeNanos;
    long ownFramesEnded;
    long lostWhileSending;
    long lostToCollision;
    long lostBufferFull;

    Endpoint(Channel channel, int index, long uavId, Supplier<UtmPoint> position,
            RandomStreams streams, long attachedAt, long framesEndedAtAttach) {
        this.channel = channel;
        this.index = index;
        this.uavId = uavId;
        this.position = position;
        this.backoffRandom = streams.stream("radio-backoff", uavId);
        this.lossRandom = streams.stream("radio-loss", uavId);
        this.attachedAt = attachedAt;
        this.framesEndedAtAttach = framesEndedAtAttach;
        this.accessTask = now -> channel.accessGranted(this, now);
    }

    /** Returns the id of the UAV this radio belongs to. */
    public long uavId() {
        return uavId;
    }

    /**
     * Queues a copy of {@code length} bytes of {@code data} from {@code offset} for broadcast
     * at the scheduler's current time; the caller may reuse its buffer at once. The frame goes
     * on the air after the UAV's earlier frames and, with carrier sense, once the medium is
     * free (reference §7.4, "Send").
     *
     * @throws IndexOutOfBoundsException if the range lies outside {@code data}
     * @throws IllegalArgumentException if {@code length} exceeds 1472 bytes
     */
    @Override
    public void broadcast(byte[] data, int offset, int length) {
        channel.enqueue(this, data, offset, length);
    }

    /** Returns this UAV's counters: its own frames, and the copies of others' frames to it. */
    public ChannelStats stats() {
        return channel.statsOf(this);
    }

    /** Returns how many of this UAV's frames wait to go on the air. */
    public int queuedFrames() {
        return queue.size();
    }
}
