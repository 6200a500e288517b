package org.mbcap.beacon;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Optional;

/**
 * Keeps the newest beacon heard from every other UAV (paper §4.1, the Listener's store;
 * reference §2.3): the receiver's own beacons, which a broadcast socket hears too, are dropped,
 * beacons without points are dropped, and a beacon whose data is clearly older than the
 * stored one's never replaces it (datagrams may arrive out of order). Resends of one
 * prediction carry the same data time give or take the network's jitter, but fresh state
 * fields, so within {@link #REORDER_TOLERANCE_NANOS} the later arrival wins. Entries expire
 * {@code expiryNanos} after their data was captured (10 s by default). It holds at most {@code
 * maxSenders} senders: a beacon from a new one beyond that is dropped ({@link Offer#FULL}),
 * never one already held, so what a datagram says cannot grow it without bound nor steer it
 * to forget a neighbour.
 *
 * <p>Thread-safe for one writer (the Listener) and any number of readers (the
 * CollisionDetector). The store is an open-addressing table of immutable {@link HeardBeacon}s
 * keyed by the sender id: an offer costs a probe and one reference store, no boxing, which
 * matters in fleets where a UAV hears hundreds of beacons a second. Readers see a consistent
 * snapshot of each slot (the beacons are immutable, so publishing them by a plain store is
 * safe). The writer probes and ages slots through private arrays of ids and data times that
 * mirror the slots, so an offer or a purge reads primitives, not one object per slot. A purge
 * marks expired slots removed in place rather than rebuilding the table, which every UAV did
 * every two seconds as neighbours left range: in a 1000-UAV fleet that was most of the
 * garbage a run made. Removed slots are reused by offers and dropped when the table is rebuilt
 * to grow or to shed them.
 */
public final class BeaconTable {

    /** What {@link #offer} did with a beacon. */
    public enum Offer {
        /** Stored as the newest beacon of its sender. */
        STORED,
        /** The receiver's own beacon. */
        OWN,
        /** A beacon without any point. */
        EMPTY,
        /** Older than the one already stored for the sender. */
        OUTDATED,
        /**
         * From a new sender while the table holds {@link #maxSenders()} already: dropped, so
         * that a flood of beacons under fresh ids (possible only where unsigned beacons are
         * accepted) cannot grow it, nor push out a neighbour it holds.
         */
        FULL
    }

    /**
     * The default bound on the senders held: far above any fleet in range of one UAV (the
     * paper flies 100; {@code bench} 1000), small enough for a 64 MB heap (about 3 kB each).
     */
    public static final int DEFAULT_MAX_SENDERS = 4096;

    /**
     * How much older a beacon's data may look and still replace the stored one: half the
     * beacon period, above delivery jitter, below the gap between two predictions.
     */
    public static final long REORDER_TOLERANCE_NANOS = 100_000_000L;

    private static final Comparator<HeardBeacon> HIGHEST_ID_FIRST =
            Comparator.comparingLong(HeardBeacon::senderId).reversed();
    private static final int INITIAL_SLOTS = 16;
    /**
     * What a removed slot holds, so that a probe walks on past it: a null there would cut off
     * the senders stored beyond it. Never handed out.
     */
    private static final HeardBeacon REMOVED = new HeardBeacon(new Beacon(Beacon.NO_UAV, 0,
            ProtocolState.NORMAL, false, Beacon.NO_UAV, 0f, 0f, 0, List.of()), 0, 0);

    private final long ownId;
    private final long expiryNanos;
    private final int maxSenders;
    /** Power-of-two sized; null slots are free. Replaced whole on growth and purge. */
    private volatile HeardBeacon[] slots = new HeardBeacon[INITIAL_SLOTS];
    /** The writer's copies of each occupied slot's sender id and data time. */
    private long[] ids = new long[INITIAL_SLOTS];
    private long[] dataTimes = new long[INITIAL_SLOTS];
    private volatile int size;
    /** Slots marked {@link #REMOVED}; they count towards the load as occupied ones do. */
    private int removed;

    /** Creates an empty table for UAV {@code ownId}, holding up to {@link #DEFAULT_MAX_SENDERS}. */
    public BeaconTable(long ownId, long expiryNanos) {
        this(ownId, expiryNanos, DEFAULT_MAX_SENDERS);
    }

    /** Creates an empty table for UAV {@code ownId} holding at most {@code maxSenders}. */
    public BeaconTable(long ownId, long expiryNanos, int maxSenders) {
        if (expiryNanos <= 0) {
            throw new IllegalArgumentException("expiry must be > 0 ns: " + expiryNanos);
        }
        if (maxSenders < 1) {
            throw new IllegalArgumentException("maxSenders must be >= 1: " + maxSenders);
        }
        this.ownId = ownId;
        this.expiryNanos = expiryNanos;
        this.maxSenders = maxSenders;
    }

    /** Returns the most senders this table holds at once. */
    public int maxSenders() {
        return maxSenders;
    }

    /** Stores {@code beacon}, received at {@code receivedAtNanos}, if it is news. */
    public Offer offer(Beacon beacon, long receivedAtNanos) {
        return offer(beacon, receivedAtNanos, null);
    }

    /**
     * Stores {@code heard} itself, if it is news: the same as {@link #offer(Beacon, long)} of
     * its beacon and receive time. A simulated channel that hands one frame to many receivers
     * at one instant dates it once and shares the immutable record among their tables.
     */
    public Offer offer(HeardBeacon heard) {
        // Read from the record's copies: the beacon itself may be out of cache by now.
        return offer(heard.senderId(), heard.hasPoints(), heard.ageNanos(), null,
                heard.receivedAtNanos(), heard);
    }

    private Offer offer(Beacon beacon, long receivedAtNanos, HeardBeacon heard) {
        return offer(beacon.senderId(), !beacon.points().isEmpty(), beacon.ageNanos(), beacon,
                receivedAtNanos, heard);
    }

    /** Stores {@code heard}, or the beacon dated then, if it is news. */
    private Offer offer(long id, boolean hasPoints, long ageNanos, Beacon beacon,
            long receivedAtNanos, HeardBeacon heard) {
        if (id == ownId) {
            return Offer.OWN;
        }
        if (!hasPoints) {
            return Offer.EMPTY;
        }
        long dataTime = receivedAtNanos - ageNanos;
        HeardBeacon[] s = slots;
        long[] keys = ids;
        int mask = s.length - 1;
        int i = (int) mix(id) & mask;
        int reuse = -1;
        HeardBeacon at;
        while ((at = s[i]) != null && (at == REMOVED || keys[i] != id)) {
            if (at == REMOVED && reuse < 0) {
                reuse = i;
            }
            i = (i + 1) & mask;
        }
        boolean added = at == null;
        if (!added && dataTime < dataTimes[i] - REORDER_TOLERANCE_NANOS) {
            return Offer.OUTDATED;
        }
        if (added && size >= maxSenders) {
            return Offer.FULL;
        }
        if (added && reuse >= 0) {
            i = reuse;
            removed--;
        }
        keys[i] = id;
        dataTimes[i] = dataTime;
        s[i] = heard != null ? heard : new HeardBeacon(beacon, receivedAtNanos, dataTime);
        if (added) {
            size++;
            if ((size + removed) * 2 > s.length) {
                // Grow if the senders alone fill three eighths; else shed the removed slots,
                // keeping the table as small as one that never removed anything.
                rehash(size * 8 > s.length * 3 ? s.length * 2 : s.length);
            }
        }
        return Offer.STORED;
    }

    /** Returns the newest beacon of {@code senderId}, whatever its age. */
    public Optional<HeardBeacon> latest(long senderId) {
        HeardBeacon[] s = slots;
        int mask = s.length - 1;
        int i = (int) mix(senderId) & mask;
        HeardBeacon at;
        while ((at = s[i]) != null && (at == REMOVED || at.senderId() != senderId)) {
            i = (i + 1) & mask;
        }
        return Optional.ofNullable(at);
    }

    /** Returns the beacons not yet expired at {@code nowNanos}, highest sender id first. */
    public List<HeardBeacon> fresh(long nowNanos) {
        List<HeardBeacon> out = new ArrayList<>(size);
        collectFresh(nowNanos, out);
        out.sort(HIGHEST_ID_FIRST);
        return out;
    }

    /**
     * Adds the beacons not yet expired at {@code nowNanos} to {@code into}, in no particular
     * order: for callers that scan them all and keep a scratch list.
     */
    public void collectFresh(long nowNanos, List<HeardBeacon> into) {
        for (HeardBeacon h : slots) {
            if (h != null && h != REMOVED && nowNanos - h.dataTimeNanos() <= expiryNanos) {
                into.add(h);
            }
        }
    }

    /** Returns every stored beacon, expired or not, highest sender id first. */
    public List<HeardBeacon> all() {
        List<HeardBeacon> out = new ArrayList<>(size);
        for (HeardBeacon h : slots) {
            if (h != null && h != REMOVED) {
                out.add(h);
            }
        }
        out.sort(HIGHEST_ID_FIRST);
        return out;
    }

    /** Removes the beacons expired at {@code nowNanos} and returns how many went. */
    public int purge(long nowNanos) {
        HeardBeacon[] s = slots;
        int expired = 0;
        for (int i = 0; i < s.length; i++) {
            HeardBeacon h = s[i];
            if (h != null && h != REMOVED && nowNanos - dataTimes[i] > expiryNanos) {
                s[i] = REMOVED;
                expired++;
            }
        }
        removed += expired;
        size -= expired;
        return expired;
    }

    /** Returns the number of senders stored. */
    public int size() {
        return size;
    }

    /**
     * Replaces the slots by a table of {@code length} holding the stored beacons, in the order
     * of the old slots and without the removed ones, then publishes it.
     */
    private void rehash(int length) {
        HeardBeacon[] from = slots;
        HeardBeacon[] to = new HeardBeacon[length];
        long[] toIds = new long[length];
        long[] toTimes = new long[length];
        int mask = length - 1;
        for (int k = 0; k < from.length; k++) {
            if (from[k] != null && from[k] != REMOVED) {
                int i = (int) mix(ids[k]) & mask;
                while (to[i] != null) {
                    i = (i + 1) & mask;
                }
                to[i] = from[k];
                toIds[i] = ids[k];
                toTimes[i] = dataTimes[k];
            }
        }
        ids = toIds;
        dataTimes = toTimes;
        removed = 0;
        slots = to;
    }

    /** SplitMix64's finaliser: spreads ids such as consecutive small numbers or MACs. */
    private static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }
}
