package org.mbcap.mission;

import org.mbcap.geo.UtmPoint;

/**
 * One waypoint of a {@link FlightPlan}: its sequence number in the autopilot's mission (home
 * is 0, the take-off 1) and its position in the run's UTM plane.
 *
 * @param seq mission sequence number, as MISSION_ITEM_REACHED reports it
 * @param point position; z above the run's reference altitude
 */
public record PlanWaypoint(int seq, UtmPoint point) {

    /** Checks the sequence number and the point. */
    public PlanWaypoint {
        if (seq < 0) {
            throw new IllegalArgumentException("seq must be >= 0: " + seq);
        }
        if (point == null) {
            throw new IllegalArgumentException("point is required");
        }
    }
}
