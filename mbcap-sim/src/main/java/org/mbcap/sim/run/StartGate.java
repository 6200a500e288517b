package org.mbcap.sim.run;

import java.util.Locale;
import java.util.OptionalLong;
import java.util.concurrent.atomic.AtomicLongArray;
import org.mbcap.control.ActionResult;
import org.mbcap.control.ExperimentHooks;
import org.mbcap.runtime.Clock;

/**
 * When each UAV of a real-time run may start: at once, or when the fleet companion says
 * {@code start} (then the physics thread takes it off its start delay later). Thread-safe: the
 * control thread opens it, the physics thread reads it.
 */
final class StartGate {

    private static final long CLOSED = Long.MIN_VALUE;

    private final AtomicLongArray startedAt;
    private final Clock clock;

    /** Creates a gate for {@code uavs} UAVs, open since {@code t0} unless {@code closed}. */
    StartGate(int uavs, Clock clock, long t0, boolean closed) {
        this.startedAt = new AtomicLongArray(uavs);
        this.clock = clock;
        for (int i = 0; i < uavs; i++) {
            startedAt.set(i, closed ? CLOSED : t0);
        }
    }

    /** Tells whether UAV {@code index} may take off at {@code now}, {@code delay} ns late. */
    boolean mayTakeOff(int index, long now, long delayNanos) {
        long at = startedAt.get(index);
        return at != CLOSED && now - at >= delayNanos;
    }

    /** Returns when the first UAV was started, if any was. */
    OptionalLong firstStart() {
        long first = Long.MAX_VALUE;
        for (int i = 0; i < startedAt.length(); i++) {
            long at = startedAt.get(i);
            if (at != CLOSED) {
                first = Math.min(first, at);
            }
        }
        return first == Long.MAX_VALUE ? OptionalLong.empty() : OptionalLong.of(first);
    }

    /**
     * Returns the companion's setup and start for UAV {@code index}, which takes off {@code
     * delaySeconds} after its start: the virtual copter's mission is loaded already, so setup
     * only confirms it.
     */
    ExperimentHooks hooks(int index, double delaySeconds) {
        return new ExperimentHooks() {
            @Override
            public ActionResult setup() {
                return ActionResult.done("ready: mission loaded");
            }

            @Override
            public ActionResult start() {
                startedAt.compareAndSet(index, CLOSED, clock.nanoTime());
                return ActionResult.done(delaySeconds > 0 ? String.format(Locale.ROOT,
                        "started: takes off in %.0f s", delaySeconds) : "started");
            }
        };
    }
}
