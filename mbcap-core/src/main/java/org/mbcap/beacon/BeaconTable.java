package org.mbcap.beacon;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ConcurrentMap;

/**
 * Keeps the newest beacon heard from every other UAV (paper §4.1, the Listener's store;
 * reference §2.3): the receiver's own beacons, which a broadcast socket hears too, are dropped,
 * beacons without points are dropped, and a beacon whose data is clearly older than the
 * stored one's never replaces it (datagrams may arrive out of order). Resends of one
 * prediction carry the same data time give or take the network's jitter, but fresh state
 * fields, so within {@link #REORDER_TOLERANCE_NANOS} the later arrival wins. Entries expire
 * {@code expiryNanos} after their data was captured (10 s by default).
 *
 * <p>Thread-safe: the Listener writes while the CollisionDetector reads.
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
        OUTDATED
    }

    /**
     * How much older a beacon's data may look and still replace the stored one: half the
     * beacon period, above delivery jitter, below the gap between two predictions.
     */
    public static final long REORDER_TOLERANCE_NANOS = 100_000_000L;

    private static final Comparator<HeardBeacon> HIGHEST_ID_FIRST =
            Comparator.comparingLong(HeardBeacon::senderId).reversed();

    private final long ownId;
    private final long expiryNanos;
    private final ConcurrentMap<Long, HeardBeacon> newest = new ConcurrentHashMap<>();

    /** Creates an empty table for UAV {@code ownId}. */
    public BeaconTable(long ownId, long expiryNanos) {
        if (expiryNanos <= 0) {
            throw new IllegalArgumentException("expiry must be > 0 ns: " + expiryNanos);
        }
        this.ownId = ownId;
        this.expiryNanos = expiryNanos;
    }

    /** Stores {@code beacon}, received at {@code receivedAtNanos}, if it is news. */
    public Offer offer(Beacon beacon, long receivedAtNanos) {
        if (beacon.senderId() == ownId) {
            return Offer.OWN;
        }
        if (beacon.points().isEmpty()) {
            return Offer.EMPTY;
        }
        HeardBeacon heard = HeardBeacon.received(beacon, receivedAtNanos);
        HeardBeacon kept = newest.merge(beacon.senderId(), heard,
                (old, neu) -> neu.dataTimeNanos() >= old.dataTimeNanos()
                        - REORDER_TOLERANCE_NANOS ? neu : old);
        return kept == heard ? Offer.STORED : Offer.OUTDATED;
    }

    /** Returns the newest beacon of {@code senderId}, whatever its age. */
    public Optional<HeardBeacon> latest(long senderId) {
        return Optional.ofNullable(newest.get(senderId));
    }

    /** Returns the beacons not yet expired at {@code nowNanos}, highest sender id first. */
    public List<HeardBeacon> fresh(long nowNanos) {
        List<HeardBeacon> out = new ArrayList<>(newest.size());
        for (HeardBeacon h : newest.values()) {
            if (!isExpired(h, nowNanos)) {
                out.add(h);
            }
        }
        out.sort(HIGHEST_ID_FIRST);
        return out;
    }

    /** Returns every stored beacon, expired or not, highest sender id first. */
    public List<HeardBeacon> all() {
        List<HeardBeacon> out = new ArrayList<>(newest.values());
        out.sort(HIGHEST_ID_FIRST);
        return out;
    }

    /** Removes the beacons expired at {@code nowNanos} and returns how many went. */
    public int purge(long nowNanos) {
        int before = newest.size();
        newest.values().removeIf(h -> isExpired(h, nowNanos));
        return before - newest.size();
    }

    /** Returns the number of senders stored. */
    public int size() {
        return newest.size();
    }

    private boolean isExpired(HeardBeacon h, long nowNanos) {
        return nowNanos - h.dataTimeNanos() > expiryNanos;
    }
}
