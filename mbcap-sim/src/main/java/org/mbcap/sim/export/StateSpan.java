package org.mbcap.sim.export;

import java.util.Objects;
import org.mbcap.beacon.ProtocolState;

/**
 * An interval during which one UAV stayed in one protocol state (paper Fig. 2).
 *
 * @param from start [s since the run start]
 * @param to end [s since the run start], not before {@code from}
 * @param state the state held in between
 */
public record StateSpan(double from, double to, ProtocolState state) {

    /** Checks that the interval is finite and not reversed. */
    public StateSpan {
        Objects.requireNonNull(state, "state");
        if (!Double.isFinite(from) || !Double.isFinite(to) || to < from) {
            throw new IllegalArgumentException("need finite from <= to: " + from + ", " + to);
        }
    }

    /** Returns the length of the interval [s]. */
    public double duration() {
        return to - from;
    }
}
