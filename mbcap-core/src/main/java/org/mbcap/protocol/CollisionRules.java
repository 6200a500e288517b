package org.mbcap.protocol;

/**
 * A collision detector's rules as a function: {@code step(state, input) -> (next state,
 * commands, events)}, with no clock, thread or copter of its own. The node that owns the
 * state hands the inputs in one at a time, applies the step's effects and publishes {@link
 * DetectorState#status()} for the beacon. {@link Figure2} is the paper's; another rule set
 * can keep the same state, inputs and effects.
 */
public interface CollisionRules {

    /** Returns the state of a UAV that has not flown yet. */
    default DetectorState initial() {
        return DetectorState.INITIAL;
    }

    /** Returns what {@code input} does to {@code state}. */
    Step step(DetectorState state, DetectorInput input);
}
