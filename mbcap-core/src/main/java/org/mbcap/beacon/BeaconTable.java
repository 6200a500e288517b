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
 * <p>Not thread-safe: its node serialises offers, purges and reads. The store is an
 * open-addressing table of immutable {@link HeardBeacon}s keyed by the sender id: an offer
 * costs a probe and one reference store, no boxing, which matters in fleets where a UAV hears
 * hundreds of beacons a second. Arrays of ids and data times mirror the slots, so an offer or
 * a purge reads primitives, not one object per slot. A purge that finds expired beacons
 * rebuilds the table without them.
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

    private final long ownId;
    private final long expiryNanos;
    private final int maxSenders;
    /** Power-of-two sized, at most half full; null slots are free. */
    private HeardBeacon[] slots = new HeardBeacon[INITIAL_SLOTS];
    /** Each occupied slot's sender id and data time. */
    private long[] ids = new long[INITIAL_SLOTS];
    private long[] dataTimes = new long[INITIAL_SLOTS];
    private int size;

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
        int mask = slots.length - 1;
        int i = (int) mix(id) & mask;
        while (slots[i] != null && ids[i] != id) {
            i = (i + 1) & mask;
        }
        boolean added = slots[i] == null;
        if (!added && dataTime < dataTimes[i] - REORDER_TOLERANCE_NANOS) {
            return Offer.OUTDATED;
        }
        if (added && size >= maxSenders) {
            return Offer.FULL;
        }
        ids[i] = id;
        dataTimes[i] = dataTime;
        slots[i] = heard != null ? heard : new HeardBeacon(beacon, receivedAtNanos, dataTime);
        if (added && ++size * 2 > slots.length) {
            rebuild(slots.length * 2, false, 0);
        }
        return Offer.STORED;
    }

    /** Returns the newest beacon of {@code senderId}, whatever its age. */
    public Optional<HeardBeacon> latest(long senderId) {
        int mask = slots.length - 1;
        int i = (int) mix(senderId) & mask;
        while (slots[i] != null && ids[i] != senderId) {
            i = (i + 1) & mask;
        }
        return Optional.ofNullable(slots[i]);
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
            if (h != null && nowNanos - h.dataTimeNanos() <= expiryNanos) {
                into.add(h);
            }
        }
    }

    /** Returns every stored beacon, expired or not, highest sender id first. */
    public List<HeardBeacon> all() {
        List<HeardBeacon> out = new ArrayList<>(size);
        for (HeardBeacon h : slots) {
            if (h != null) {
                out.add(h);
            }
        }
        out.sort(HIGHEST_ID_FIRST);
        return out;
    }

    /** Removes the beacons expired at {@code nowNanos} and returns how many went. */
    public int purge(long nowNanos) {
        int expired = 0;
        for (int i = 0; i < slots.length; i++) {
            if (slots[i] != null && nowNanos - dataTimes[i] > expiryNanos) {
                expired++;
            }
        }
        if (expired > 0) {
            rebuild(slots.length, true, nowNanos);
        }
        return expired;
    }

    /** Returns the number of senders stored. */
    public int size() {
        return size;
    }

    /**
     * Replaces the slots by a table of {@code length} holding the stored beacons, in the order
     * of the old slots; with {@code dropExpired}, only those not expired at {@code nowNanos}.
     */
    private void rebuild(int length, boolean dropExpired, long nowNanos) {
        HeardBeacon[] from = slots;
        HeardBeacon[] to = new HeardBeacon[length];
        long[] toIds = new long[length];
        long[] toTimes = new long[length];
        int mask = length - 1;
        int kept = 0;
        for (int k = 0; k < from.length; k++) {
            if (from[k] != null && (!dropExpired || nowNanos - dataTimes[k] <= expiryNanos)) {
                int i = (int) mix(ids[k]) & mask;
                while (to[i] != null) {
                    i = (i + 1) & mask;
                }
                to[i] = from[k];
                toIds[i] = ids[k];
                toTimes[i] = dataTimes[k];
                kept++;
            }
        }
        slots = to;
        ids = toIds;
        dataTimes = toTimes;
        size = kept;
    }

    /** SplitMix64's finaliser: spreads ids such as consecutive small numbers or MACs. */
    private static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }
}
