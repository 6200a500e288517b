package org.mbcap.control;

import java.time.InstantSource;

/**
 * A sender's message counter: strictly increasing, and started from the wall clock in
 * microseconds so a sender that restarts goes on above the counters it used before (a
 * receiver refuses any counter not above the last it saw). Thread-safe.
 */
public final class MessageCounter {

    private final InstantSource wall;
    private long last;

    /** Creates a counter on the wall clock {@code wall}. */
    public MessageCounter(InstantSource wall) {
        this.wall = wall;
    }

    /** Returns the next counter value. */
    public synchronized long next() {
        long micros = Math.multiplyExact(wall.millis(), 1000L);
        last = Math.max(last + 1, Math.max(1, micros));
        return last;
    }
}
