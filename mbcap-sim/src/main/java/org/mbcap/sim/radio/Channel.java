package org.mbcap.sim.radio;

import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.function.Supplier;
import org.mbcap.geo.UtmPoint;
import org.mbcap.sim.engine.RandomStreams;
import org.mbcap.sim.engine.EventScheduler;
import org.mbcap.sim.engine.Phase;

/**
 * The shared wireless medium of one fast-time run (reference §7.4): every UAV's {@link
 * Endpoint} broadcasts into it, and it hands each frame, at the end of its airtime, to every
 * other UAV that heard it.
 *
 * <p>A frame waits behind its sender's earlier frames, then for the medium ({@link
 * CarrierSense}, if on), then occupies the air for its {@link Airtime}. At every other UAV
 * within the audible range it is lost, in this order, for range (the 5 GHz PER draw), because
 * that UAV transmitted during any part of it (half duplex), because another audible frame
 * overlapped it in time there (collision detection: both are lost, no capture), or because the
 * receive buffer is full; otherwise it is delivered. UAVs beyond the audible range never see
 * it and count it as lost out of range.
 *
 * <p>Differs from ArduSim (reference §12, quirk 5; Decision 6): no polling and no sleeping,
 * so delivery falls only as channel load and range predict, instead of to 28 % of beacons at 5
 * UAVs. The receive buffer is drained the moment a frame is delivered (the integrator decodes
 * at once), so it fills only if a frame is larger than the buffer; its counter is kept.
 *
 * <p>Positions are read through the suppliers given to {@link #attach}, at most once every
 * {@link ChannelConfig#positionRefreshNanos()} (or on {@link #refreshPositions()}), into
 * {@link NeighbourLists}: a frame costs about its neighbours, not the fleet, and reaches them
 * in index order.
 *
 * <p>Wiring, one channel per run and one endpoint per UAV:
 * <pre>{@code
 * Channel channel = new Channel(ChannelConfig.defaults(), scheduler, runSeed);
 * Endpoint radio = channel.attach(id, copter::position, listener::onDatagram);
 * // radio is the org.mbcap.net.Radio the UAV's Beaconing task sends through
 * }</pre>
 *
 * <p>What the loops over a frame's receivers read and write (each UAV's own frame times, its
 * reception state, whether it contends, its received count) lies in one {@code long[]}, a
 * 64-byte line per UAV: a frame to 80 neighbours touches 80 lines of one small array instead
 * of 80 endpoints scattered over the heap with their queues and random streams.
 *
 * <p>Single-threaded: call it from the scheduler's thread only.
 */
public final class Channel {

    /** Longs per UAV in {@link #hot}. */
    static final int STRIDE = 8;
    /** Start of the UAV's latest own frame. */
    static final int TX_START = 0;
    /** End of the UAV's latest own frame. */
    static final int TX_END = 1;
    /** End of the own frame before it (half duplex looks at both). */
    static final int PREV_TX_END = 2;
    /** End of the latest frame audible at the UAV. */
    static final int AIR_END = 3;
    /** The frame (if any) still clean at the UAV. */
    static final int CLEAN = 4;
    /** The clean frame before it. */
    static final int PREV_CLEAN = 5;
    /** 1 while the UAV contends for the medium (its backoff can freeze), else 0. */
    static final int CONTENDING = 6;
    /** Frames of others the UAV received. */
    static final int RECEIVED = 7;

    private final ChannelConfig config;
    private final EventScheduler scheduler;
    private final RandomStreams streams;
    private final CarrierSense carrierSense;
    private final LinkLoss linkLoss;
    private final NeighbourLists grid;
    private final boolean positionsMatter;
    private final long createdAt;
    private final Map<Long, Endpoint> byId = new HashMap<>();
    private final ArrayDeque<Transmission> spare = new ArrayDeque<>();
    private Endpoint[] endpoints = new Endpoint[16];
    private Receiver[] receivers = new Receiver[16];
    private long[] hot = new long[16 * STRIDE];
    private int count;
    private double[] xs = new double[16];
    private double[] ys = new double[16];
    private int[] scratchIndices = new int[16];
    private double[] scratchDistances = new double[16];
    private long epoch;
    private boolean stale = true;
    private long refreshedAt;
    private long lastFrame;
    private long framesEnded;
    private FrameReceivers frameReceivers;
    private int[] batch = new int[16];

    /** Creates an empty channel whose random streams derive from {@code seed}. */
    public Channel(ChannelConfig config, EventScheduler scheduler, long seed) {
        this(config, scheduler, new RandomStreams(seed));
    }

    /** Creates an empty channel that draws its randomness from {@code streams}. */
    public Channel(ChannelConfig config, EventScheduler scheduler, RandomStreams streams) {
        this.config = Objects.requireNonNull(config, "config");
        this.scheduler = Objects.requireNonNull(scheduler, "scheduler");
        this.streams = Objects.requireNonNull(streams, "streams");
        this.carrierSense = new CarrierSense(config, scheduler);
        this.linkLoss = new LinkLoss(config, streams.stream("radio-link", 0).nextLong());
        this.grid = new NeighbourLists(config.audibleRange());
        this.positionsMatter = config.rangeModel() != RangeModel.UNRESTRICTED;
        this.createdAt = scheduler.now();
    }

    /** Returns the channel's settings. */
    public ChannelConfig config() {
        return config;
    }

    /**
     * Attaches UAV {@code uavId}, whose position {@code position} supplies (read on the
     * scheduler's thread, at transmission times), and whose datagrams go to {@code receiver}.
     * Returns the UAV's radio.
     *
     * @throws IllegalArgumentException if the id is attached already
     */
    public Endpoint attach(long uavId, Supplier<UtmPoint> position, Receiver receiver) {
        Objects.requireNonNull(position, "position");
        Objects.requireNonNull(receiver, "receiver");
        if (byId.containsKey(uavId)) {
            throw new IllegalArgumentException("UAV " + uavId + " is attached already");
        }
        if (count == endpoints.length) {
            int size = 2 * count;
            endpoints = Arrays.copyOf(endpoints, size);
            receivers = Arrays.copyOf(receivers, size);
            hot = Arrays.copyOf(hot, size * STRIDE);
            xs = Arrays.copyOf(xs, size);
            ys = Arrays.copyOf(ys, size);
            scratchIndices = new int[size];
            scratchDistances = new double[size];
            batch = new int[size];
        }
        Endpoint e = new Endpoint(this, count, uavId, position, streams,
                scheduler.now(), framesEnded);
        int b = count * STRIDE;
        hot[b + TX_START] = Endpoint.NEVER;
        hot[b + TX_END] = Endpoint.NEVER;
        hot[b + PREV_TX_END] = Endpoint.NEVER;
        hot[b + AIR_END] = Endpoint.NEVER;
        hot[b + CLEAN] = Endpoint.NO_FRAME;
        hot[b + PREV_CLEAN] = Endpoint.NO_FRAME;
        receivers[count] = receiver;
        endpoints[count++] = e;
        byId.put(uavId, e);
        stale = true;
        return e;
    }

    /**
     * Hands each frame's deliveries to {@code sink} in one call, instead of one call to each
     * receiving UAV's {@link Receiver}: a fast-time run sorts a frame's 80 receivers into
     * those that hold it already and those that need it in one pass. The counters and the
     * rules are the same; null goes back to the receivers.
     */
    public void deliverFramesTo(FrameReceivers sink) {
        this.frameReceivers = sink;
    }

    /** Returns the radio of UAV {@code uavId}, if attached. */
    public Optional<Endpoint> endpoint(long uavId) {
        return Optional.ofNullable(byId.get(uavId));
    }

    /** Reads every position now and rebuilds the spatial index. */
    public void refreshPositions() {
        refresh(scheduler.now());
    }

    /** Returns the counters of the whole run: the sums over every UAV. */
    public ChannelStats stats() {
        long[] sum = new long[9];
        for (int i = 0; i < count; i++) {
            ChannelStats s = statsOf(endpoints[i]);
            sum[0] += s.sent();
            sum[1] += s.waitedForOwnFrame();
            sum[2] += s.deferred();
            sum[3] += s.lostOutOfRange();
            sum[4] += s.lostWhileSending();
            sum[5] += s.lostToCollision();
            sum[6] += s.lostBufferFull();
            sum[7] += s.received();
            sum[8] += s.airtimeNanos();
        }
        return new ChannelStats(sum[0], sum[1], sum[2], sum[3], sum[4], sum[5], sum[6], sum[7],
                sum[8], scheduler.now() - createdAt);
    }

    ChannelStats statsOf(Endpoint x) {
        // Every frame of another UAV that ended since x attached was offered to x once; those
        // x never saw were beyond its audible range.
        long offered = framesEnded - x.framesEndedAtAttach - x.ownFramesEnded;
        long received = hot[x.index * STRIDE + RECEIVED];
        long decided = x.lostWhileSending + x.lostToCollision + x.lostBufferFull + received;
        return new ChannelStats(x.sent, x.waitedForOwnFrame, x.deferred, offered - decided,
                x.lostWhileSending, x.lostToCollision, x.lostBufferFull, received,
                x.airtimeNanos, scheduler.now() - x.attachedAt);
    }

    void enqueue(Endpoint x, byte[] data, int offset, int length) {
        Objects.checkFromIndexSize(offset, length, data.length);
        if (length > Airtime.MAX_PAYLOAD_BYTES) {
            throw new IllegalArgumentException("a datagram holds at most "
                    + Airtime.MAX_PAYLOAD_BYTES + " bytes: " + length);
        }
        Transmission tx = spare.isEmpty() ? new Transmission(this) : spare.pop();
        tx.load(x, Arrays.copyOfRange(data, offset, offset + length));
        x.sent++;
        x.queue.addLast(tx);
        if (x.access != Endpoint.Access.IDLE) {
            x.waitedForOwnFrame++;
            return;
        }
        requestAccess(x, scheduler.now(), false);
    }

    void accessGranted(Endpoint x, long now) {
        if (x.access == Endpoint.Access.CONTENDING && now == x.accessAt) {
            start(x, now);
        }
    }

    private void requestAccess(Endpoint x, long now, boolean afterOwnFrame) {
        if (!config.carrierSense()) {
            start(x, now);
            return;
        }
        updateNeighbours(x, now);
        if (carrierSense.mayStartNow(x, now, afterOwnFrame, hot)) {
            start(x, now);
        } else {
            hot[x.index * STRIDE + CONTENDING] = 1;
        }
    }

    private void start(Endpoint x, long now) {
        Transmission tx = x.queue.pollFirst();
        long seq = ++lastFrame;
        long end = now + Airtime.nanos(tx.data.length);
        tx.seq = seq;
        tx.start = now;
        tx.end = end;
        x.access = Endpoint.Access.SENDING;
        long[] h = hot;
        int xb = x.index * STRIDE;
        h[xb + PREV_TX_END] = h[xb + TX_END];
        h[xb + TX_START] = now;
        h[xb + TX_END] = end;
        h[xb + CONTENDING] = 0;
        x.airtimeNanos += end - now;
        updateNeighbours(x, now);
        tx.setReceivers(x.neighbours, x.distances, x.neighbourCount);
        boolean collisions = config.collisionDetection();
        boolean sensing = config.carrierSense();
        int[] neighbours = x.neighbours;
        for (int k = 0; k < x.neighbourCount; k++) {
            int rb = neighbours[k] * STRIDE;
            if (collisions) {
                // At most one frame at a time is clean at r: a frame that starts while another
                // is audible there spoils both (no capture effect).
                if (h[rb + AIR_END] > now) {
                    h[rb + CLEAN] = Endpoint.NO_FRAME;
                } else {
                    h[rb + PREV_CLEAN] = h[rb + CLEAN];
                    h[rb + CLEAN] = seq;
                }
                h[rb + AIR_END] = Math.max(h[rb + AIR_END], end);
            }
            if (sensing && h[rb + CONTENDING] != 0) {
                carrierSense.frameStarted(endpoints[neighbours[k]], now, end);
            }
        }
        scheduler.at(end, Phase.RADIO, tx);
    }

    void endOfAirtime(Transmission tx) {
        long now = tx.end;
        long txStart = tx.start;
        long seq = tx.seq;
        Endpoint s = tx.sender;
        framesEnded++;
        s.ownFramesEnded++;
        byte[] data = tx.data;
        int length = data.length;
        boolean collisions = config.collisionDetection();
        boolean draws = linkLoss.draws();
        // The receive buffer is drained the moment a frame is delivered (class comment), so it
        // is empty at every arrival: only a frame larger than the buffer finds it full.
        boolean tooBig = length > config.receiveBufferBytes();
        long[] h = hot;
        Receiver[] sinks = receivers;
        FrameReceivers whole = frameReceivers;
        int[] got = batch;
        int gotCount = 0;
        int[] rs = tx.receivers;
        for (int k = 0; k < tx.receiverCount; k++) {
            int ri = rs[k];
            if (draws && linkLoss.lost(s, endpoints[ri], tx.distances[k], txStart)) {
                continue;
            }
            int rb = ri * STRIDE;
            // r's frames never overlap each other; if its latest began just now, the one
            // before is the one that may have overlapped this frame.
            boolean rSent = h[rb + TX_START] < now ? h[rb + TX_END] > txStart
                    : h[rb + PREV_TX_END] > txStart;
            if (rSent) {
                endpoints[ri].lostWhileSending++;
            } else if (collisions && h[rb + CLEAN] != seq && h[rb + PREV_CLEAN] != seq) {
                endpoints[ri].lostToCollision++;
            } else if (tooBig) {
                endpoints[ri].lostBufferFull++;
            } else {
                h[rb + RECEIVED]++;
                if (whole != null) {
                    got[gotCount++] = ri;
                } else {
                    sinks[ri].receive(s.uavId, data, length, now);
                }
            }
        }
        if (gotCount > 0) {
            whole.received(s.uavId, data, length, now, got, gotCount);
        }
        tx.clear();
        spare.push(tx);
        if (s.queue.isEmpty()) {
            s.access = Endpoint.Access.IDLE;
        } else {
            requestAccess(s, now, true);
        }
    }

    private void updateNeighbours(Endpoint x, long now) {
        if (stale || positionsMatter && now - refreshedAt >= config.positionRefreshNanos()) {
            refresh(now);
        }
        if (x.neighbourEpoch == epoch) {
            return;
        }
        boolean withDistances = linkLoss.draws();
        int n = grid.query(x.index, scratchIndices, scratchDistances, withDistances);
        if (x.neighbours.length < n) {
            int size = Math.max(n, x.neighbours.length + x.neighbours.length / 2);
            x.neighbours = new int[size];
            x.distances = new double[size];
        }
        System.arraycopy(scratchIndices, 0, x.neighbours, 0, n);
        if (withDistances) {
            // Only the 5 GHz loss draw reads them.
            System.arraycopy(scratchDistances, 0, x.distances, 0, n);
        }
        x.neighbourCount = n;
        x.neighbourEpoch = epoch;
    }

    private void refresh(long now) {
        if (positionsMatter) {
            for (int i = 0; i < count; i++) {
                UtmPoint p = endpoints[i].position.get();
                xs[i] = p.x();
                ys[i] = p.y();
            }
        }
        grid.rebuild(xs, ys, count);
        epoch++;
        refreshedAt = now;
        stale = false;
    }
}
