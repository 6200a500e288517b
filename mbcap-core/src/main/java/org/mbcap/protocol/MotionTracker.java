package org.mbcap.protocol;

import java.util.ArrayDeque;
import java.util.List;
import java.util.Optional;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.UtmPoint;

/**
 * Turns the stream of telemetry samples into {@link MotionState}s: filters the acceleration
 * (Eq. 1) and remembers the last three positions (reference §1.7).
 *
 * <p>Not thread-safe: its node feeds it one sample at a time and publishes the states.
 */
public final class MotionTracker {

    private static final int POSITIONS = 3;

    private final AccelerationFilter filter = new AccelerationFilter();
    private final ArrayDeque<UtmPoint> positions = new ArrayDeque<>(POSITIONS);
    private MotionState current;

    /** Feeds one sample; samples not newer than the last one are ignored. */
    public void update(Telemetry t) {
        MotionState last = current;
        if (last != null && t.timeNanos() <= last.timeNanos()) {
            return;
        }
        double a = filter.update(t.groundSpeed(), t.timeNanos());
        if (positions.size() == POSITIONS) {
            positions.removeFirst();
        }
        positions.addLast(t.position());
        current = new MotionState(t, a, List.copyOf(positions));
    }

    /** Returns the newest motion state, or empty before the first sample. */
    public Optional<MotionState> current() {
        return Optional.ofNullable(current);
    }
}
