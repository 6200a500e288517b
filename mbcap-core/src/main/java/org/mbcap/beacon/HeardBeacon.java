package org.mbcap.beacon;

import java.util.List;
import java.util.Objects;
import org.mbcap.geo.UtmPoint;

/**
 * A beacon as a receiver keeps it: the beacon plus when, on the receiver's own clock, it
 * arrived and its data was captured. Immutable, with value equality over those three.
 *
 * <p>It also carries the horizontal extent of the beacon's points, computed once: the risk
 * check (paper §4.4) first asks whether that box meets the own prediction's reach, which
 * rules out most neighbours with four comparisons instead of a walk over their points. It
 * keeps copies of the fields a {@link BeaconTable} offer reads, too, so that storing it
 * touches this object only. A class rather than a record only to hold these.
 */
public final class HeardBeacon {

    private final Beacon beacon;
    private final long receivedAtNanos;
    private final long dataTimeNanos;
    private final double minX;
    private final double maxX;
    private final double minY;
    private final double maxY;
    private final long senderId;
    private final long ageNanos;
    private final boolean hasPoints;

    /**
     * Creates the record of {@code beacon}.
     *
     * @param beacon the decoded beacon
     * @param receivedAtNanos receiver's clock when the datagram arrived [ns]
     * @param dataTimeNanos receiver's clock when the sender captured the data: received minus
     *     the beacon's age, taking propagation as 0 (reference §2.1); point k is predicted for
     *     {@code dataTimeNanos + k * hop}
     */
    public HeardBeacon(Beacon beacon, long receivedAtNanos, long dataTimeNanos) {
        this.beacon = Objects.requireNonNull(beacon, "beacon");
        this.receivedAtNanos = receivedAtNanos;
        this.dataTimeNanos = dataTimeNanos;
        double x0 = Double.POSITIVE_INFINITY;
        double x1 = Double.NEGATIVE_INFINITY;
        double y0 = Double.POSITIVE_INFINITY;
        double y1 = Double.NEGATIVE_INFINITY;
        this.senderId = beacon.senderId();
        this.ageNanos = beacon.ageNanos();
        List<UtmPoint> points = beacon.points();
        this.hasPoints = !points.isEmpty();
        for (int i = 0; i < points.size(); i++) {
            UtmPoint p = points.get(i);
            x0 = Math.min(x0, p.x());
            x1 = Math.max(x1, p.x());
            y0 = Math.min(y0, p.y());
            y1 = Math.max(y1, p.y());
        }
        minX = x0;
        maxX = x1;
        minY = y0;
        maxY = y1;
    }

    /** Dates a beacon received at {@code receivedAtNanos}. */
    public static HeardBeacon received(Beacon beacon, long receivedAtNanos) {
        return new HeardBeacon(beacon, receivedAtNanos, receivedAtNanos - beacon.ageNanos());
    }

    /** Returns the decoded beacon. */
    public Beacon beacon() {
        return beacon;
    }

    /** Returns the receiver's clock when the datagram arrived [ns]. */
    public long receivedAtNanos() {
        return receivedAtNanos;
    }

    /** Returns the receiver's clock when the sender captured the data [ns]. */
    public long dataTimeNanos() {
        return dataTimeNanos;
    }

    /** Returns the sender's id. */
    public long senderId() {
        return senderId;
    }

    /** The beacon's age field [ns], for the table. */
    long ageNanos() {
        return ageNanos;
    }

    /** Tells whether the beacon carries any point, for the table. */
    boolean hasPoints() {
        return hasPoints;
    }

    /**
     * Tells whether some point of the beacon may lie strictly inside the box (x0, x1) × (y0,
     * y1): false means none does. Never true for a beacon without points.
     */
    public boolean mayMeet(double x0, double x1, double y0, double y1) {
        return maxX > x0 && minX < x1 && maxY > y0 && minY < y1;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof HeardBeacon h && beacon.equals(h.beacon)
                && receivedAtNanos == h.receivedAtNanos && dataTimeNanos == h.dataTimeNanos;
    }

    @Override
    public int hashCode() {
        return Objects.hash(beacon, receivedAtNanos, dataTimeNanos);
    }

    @Override
    public String toString() {
        return "HeardBeacon[beacon=" + beacon + ", receivedAtNanos=" + receivedAtNanos
                + ", dataTimeNanos=" + dataTimeNanos + "]";
    }
}
