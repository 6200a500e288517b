package org.mbcap.sim.experiment;

import java.util.Arrays;
import org.mbcap.beacon.DecodeResult;
import org.mbcap.runtime.Listener;

/**
 * Holds the datagrams delivered to one UAV until its CollisionDetector next reads its beacon
 * table, then hands them to its Listener in arrival order with their arrival times.
 *
 * <p>Only the detector reads the table, once a period, so the table it reads is the same as
 * if each datagram had been stored on arrival; but a delivery becomes one append instead of a
 * walk through another UAV's table, and the walk happens once, in cache, right before the
 * detector reads. Fast-time only; on threads the Listener stores on arrival.
 */
final class Inbox {

    private Object[] items = new Object[16];
    private long[] times = new long[16];
    private int size;

    /** Appends datagram {@code d}, delivered at {@code now}. */
    void add(DecodeResult d, long now) {
        if (size == items.length) {
            items = Arrays.copyOf(items, size * 2);
            times = Arrays.copyOf(times, size * 2);
        }
        items[size] = d;
        times[size] = now;
        size++;
    }

    /** Hands every held datagram to {@code listener}, oldest first, and empties. */
    void drainTo(Listener listener) {
        for (int k = 0; k < size; k++) {
            listener.onDecoded((DecodeResult) items[k], times[k]);
            items[k] = null;
        }
        size = 0;
    }
}
