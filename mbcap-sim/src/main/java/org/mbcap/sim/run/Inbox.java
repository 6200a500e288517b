package org.mbcap.sim.run;

import java.util.Arrays;
import org.mbcap.beacon.DecodeResult;
import org.mbcap.beacon.HeardBeacon;
import org.mbcap.runtime.Listener;

/**
 * Holds the datagrams delivered to each UAV until its CollisionDetector next reads its beacon
 * table, then hands them to its Listener in arrival order with their arrival times.
 *
 * <p>Only the detector reads the table, once a period, so the table it reads is the same as
 * if each datagram had been stored on arrival; but a delivery becomes one append instead of a
 * walk through another UAV's table, and the walk happens once, in cache, right before the
 * detector reads. Fast-time only; on threads the Listener stores on arrival.
 *
 * <p>One store for the whole fleet, indexed by the receiver's channel index: a delivery reads
 * the receiver's fill from one small {@code int[]} and writes one reference, which every
 * receiver of the same frame shares, so it touches one cache line of the receiver's, not an
 * object and two arrays. A well-formed frame is held as the {@link HeardBeacon} its
 * receivers' tables store (dated once, not once per receiver); a malformed one as a {@link
 * Copy}.
 */
final class Inbox {

    /** A frame the codec rejected, as it arrived: shared by every receiver of that frame. */
    record Copy(DecodeResult decoded, long arrivedAt) {
    }

    private static final int INITIAL = 16;

    private final Object[][] items;
    private final int[] sizes;
    /** How many each inbox held when last drained. */
    private final int[] lastSizes;

    /** Creates empty inboxes for receivers {@code 0 .. receivers - 1}. */
    Inbox(int receivers) {
        items = new Object[receivers][];
        sizes = new int[receivers];
        lastSizes = new int[receivers];
    }

    /** Appends a frame as the run dated it, a {@link HeardBeacon} or a {@link Copy}. */
    void add(int receiver, Object dated) {
        append(receiver, dated);
    }

    /** Appends {@code decoded}, arrived at {@code arrivedAt}, to the inbox of {@code receiver}. */
    void add(int receiver, DecodeResult decoded, long arrivedAt) {
        if (decoded instanceof DecodeResult.Decoded d) {
            append(receiver, HeardBeacon.received(d.beacon(), arrivedAt));
        } else {
            append(receiver, new Copy(decoded, arrivedAt));
        }
    }

    private void append(int receiver, Object copy) {
        Object[] held = items[receiver];
        int size = sizes[receiver];
        if (held == null || size == held.length) {
            held = held == null ? new Object[lastSizes[receiver] + INITIAL]
                    : Arrays.copyOf(held, size * 2);
            items[receiver] = held;
        }
        held[size] = copy;
        sizes[receiver] = size + 1;
    }

    /** Hands every datagram held for {@code receiver} to {@code listener}, oldest first. */
    void drainTo(int receiver, Listener listener) {
        Object[] held = items[receiver];
        int size = sizes[receiver];
        for (int k = 0; k < size; k++) {
            if (held[k] instanceof HeardBeacon h) {
                listener.onHeard(h);
            } else {
                Copy c = (Copy) held[k];
                listener.onDecoded(c.decoded(), c.arrivedAt());
            }
        }
        // A fresh array next time: G1's write barrier skips stores into young objects, and an
        // inbox reused for minutes would be old, each append a card for the collector to scan.
        // Sized for as many as last time, so a period's appends rarely grow it.
        items[receiver] = null;
        lastSizes[receiver] = size;
        sizes[receiver] = 0;
    }
}
