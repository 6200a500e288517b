package org.mbcap.sim.engine;

/** A scheduled event that can be called off before it runs. */
@FunctionalInterface
public interface Cancellable {

    /** Prevents the event (and, for a repeating one, every later run) from running. */
    void cancel();
}
