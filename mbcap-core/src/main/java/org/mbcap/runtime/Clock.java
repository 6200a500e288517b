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

    /** Returns the JVM's monotonic clock. */
    static Clock system() {
        return System::nanoTime;
    }
}
