package org.mbcap.protocol;

import java.util.List;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.UtmPoint;

/**
 * What a UAV knows of its own motion at one telemetry sample: the sample, the filtered
 * acceleration (Eq. 1) and the last three positions (reference §1.7), oldest first.
 *
 * @param telemetry the newest sample
 * @param acceleration filtered ground acceleration [m/s²]
 * @param recentPositions up to the last three positions, oldest first, the newest last
 */
public record MotionState(Telemetry telemetry, double acceleration,
        List<UtmPoint> recentPositions) {

    /** Copies the positions. */
    public MotionState {
        recentPositions = List.copyOf(recentPositions);
    }

    /** Returns when the sample was captured [ns]. */
    public long timeNanos() {
        return telemetry.timeNanos();
    }

    /** Returns the current position. */
    public UtmPoint position() {
        return telemetry.position();
    }

    /** Returns the current ground speed [m/s]. */
    public double speed() {
        return telemetry.groundSpeed();
    }

    /**
     * Tells whether the UAV moves away from {@code p}: over the last three positions the
     * horizontal distance to {@code p} grows strictly at every step (reference §3.4 step 3.3,
     * §4). False with fewer than three positions.
     */
    public boolean isMovingAwayFrom(UtmPoint p) {
        if (recentPositions.size() < 3) {
            return false;
        }
        double previous = recentPositions.get(0).distance2d(p);
        for (int i = 1; i < recentPositions.size(); i++) {
            double d = recentPositions.get(i).distance2d(p);
            if (!(d > previous)) {
                return false;
            }
            previous = d;
        }
        return true;
    }
}
