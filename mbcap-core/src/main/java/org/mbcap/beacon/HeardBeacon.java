package org.mbcap.beacon;

/**
 * A beacon as a receiver keeps it: the beacon plus when, on the receiver's own clock, it
 * arrived and its data was captured.
 *
 * @param beacon the decoded beacon
 * @param receivedAtNanos receiver's clock when the datagram arrived [ns]
 * @param dataTimeNanos receiver's clock when the sender captured the data: received minus the
 *     beacon's age, taking propagation as 0 (reference §2.1); point k is predicted for
 *     {@code dataTimeNanos + k * hop}
 */
public record HeardBeacon(Beacon beacon, long receivedAtNanos, long dataTimeNanos) {

    /** Dates a beacon received at {@code receivedAtNanos}. */
    public static HeardBeacon received(Beacon beacon, long receivedAtNanos) {
        return new HeardBeacon(beacon, receivedAtNanos, receivedAtNanos - beacon.ageNanos());
    }

    /** Returns the sender's id. */
    public long senderId() {
        return beacon.senderId();
    }
}
