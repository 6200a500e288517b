package org.mbcap.sim.fleet;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.UtmPoint;
import org.mbcap.log.JsonlEventLog;
import org.mbcap.protocol.ProtocolEvent;
import org.mbcap.sim.export.Marker;
import org.mbcap.sim.export.MarkerKind;
import org.mbcap.sim.world.CollisionMonitor;

/**
 * Turns what happens in a run into records: protocol events into state spans, map markers and
 * event-log lines; collisions into markers and lines. Shared by the fast-time and the real-time
 * runs. Thread-safe.
 */
public final class RunRecorder {

    /** How a UAV's true position is read, under whatever lock the run needs. */
    @FunctionalInterface
    public interface Positions {
        /** Returns the true position of {@code uav}. */
        UtmPoint of(SimUav uav);
    }

    private final Optional<JsonlEventLog> log;
    private final long originNanos;
    private final Positions positions;
    private final List<Marker> markers = new ArrayList<>();

    public RunRecorder(Optional<JsonlEventLog> log, long originNanos, Positions positions) {
        this.log = log;
        this.originNanos = originNanos;
        this.positions = positions;
    }

    /** Returns seconds since the run's origin. */
    public double seconds(long nanos) {
        return (nanos - originNanos) / 1e9;
    }

    /** Records a sim-level event line, e.g. "takeoff" or "finished". */
    public void record(long nanos, long uav, String event) {
        log.ifPresent(l -> l.record(nanos, uav, event));
    }

    /** Records protocol event {@code e} of {@code u}. */
    public void onProtocolEvent(SimUav u, ProtocolEvent e) {
        log.ifPresent(l -> l.onEvent(e));
        double t = seconds(e.timeNanos());
        if (e instanceof ProtocolEvent.StateChanged s) {
            u.stateChanged(t, s.to());
            if (s.from() == ProtocolState.NORMAL && s.to() == ProtocolState.STAND_STILL) {
                mark(new Marker(MarkerKind.STOP, t, positions.of(u), List.of(u.id(),
                        s.otherId()), "stopped for UAV " + s.otherId()));
            } else if (s.to() == ProtocolState.EMERGENCY_LAND) {
                mark(new Marker(MarkerKind.EMERGENCY_LAND, t, positions.of(u), List.of(u.id()),
                        s.reason()));
            }
        } else if (e instanceof ProtocolEvent.RiskDetected r) {
            mark(new Marker(MarkerKind.RISK, t, r.location(), List.of(u.id(), r.otherId()),
                    "risk with UAV " + r.otherId()));
        }
    }

    /** Records collision event {@code e}, at its end. */
    public void onCollision(CollisionMonitor.Event e) {
        long nanos = originNanos + Math.round(e.end() * 1e9);
        log.ifPresent(l -> l.record(nanos, e.uavA(), "collision", "other", e.uavB(),
                "severity", e.severity().name(), "start", e.start(), "end", e.end(),
                "minDistance", e.minDistance(), "landing", e.involvesLanding()));
        MarkerKind kind = e.severity() == CollisionMonitor.Severity.HARD
                ? MarkerKind.HARD_COLLISION : MarkerKind.SOFT_COLLISION;
        mark(new Marker(kind, e.start(), new UtmPoint(e.x(), e.y(), 0), List.of(e.uavA(),
                e.uavB()), String.format(Locale.ROOT, "%.2f m", e.minDistance())));
    }

    private synchronized void mark(Marker m) {
        markers.add(m);
    }

    /** Returns the markers so far, in the order they were recorded. */
    public synchronized List<Marker> markers() {
        return List.copyOf(markers);
    }
}
