package org.mbcap.runtime;

import java.time.Duration;

/** A clock that moves only when told to, for tests and the fast-time engine. Thread-safe. */
public final class ManualClock implements Clock {

    private volatile long now;

    /** Creates a clock reading {@code startNanos}. */
    public ManualClock(long startNanos) {
        this.now = startNanos;
    }

    @Override
    public long nanoTime() {
        return now;
    }

    /** Moves the clock forward by {@code d}. */
    public synchronized void advance(Duration d) {
        advanceNanos(d.toNanos());
    }

    /** Moves the clock forward by {@code nanos} (>= 0). */
    public synchronized void advanceNanos(long nanos) {
        if (nanos < 0) {
            throw new IllegalArgumentException("a clock cannot go back: " + nanos);
        }
        now += nanos;
    }

    /** Sets the clock to {@code nanos}, not earlier than now. */
    public synchronized void set(long nanos) {
        if (nanos < now) {
            throw new IllegalArgumentException("a clock cannot go back: " + nanos + " < " + now);
        }
        now = nanos;
    }
}
