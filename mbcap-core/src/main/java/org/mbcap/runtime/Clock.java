package org.mbcap.runtime;

/**
 * A monotonic clock in nanoseconds: the system clock on a real UAV and in real-time runs, the
 * event scheduler's virtual clock in fast-time runs (ARCHITECTURE.md, "One idea"). Only
 * differences between readings mean anything.
 */
@FunctionalInterface
public interface Clock {

    /** Returns the current time [ns]. */
    long nanoTime();

    /**
     * Returns how long {@code nanos} of this clock last on the JVM's clock [ns], for a thread
     * that sleeps until a due time: the same for the system clock, shorter for a clock that
     * runs faster than the wall (a sped-up SITL run, docs/via-mavlink.md).
     */
    default long wallNanos(long nanos) {
        return nanos;
    }

    /** Returns the JVM's monotonic clock. */
    static Clock system() {
        return System::nanoTime;
    }
}
