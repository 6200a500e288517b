package org.mbcap.mission;

import java.util.List;
import org.mbcap.geo.UtmPoint;

/**
 * The mission as the protocol predicts along it: the take-off point and the waypoints with
 * coordinates, in UTM (reference §9.3, the "simplified mission").
 *
 * <p>Several points may share one sequence number: the circle a LOITER_TURNS flies is one
 * item of the autopilot's mission and several points of the plan.
 *
 * @param waypoints the take-off point first, then every waypoint in flight order
 * @param finalSeq the sequence number whose MISSION_ITEM_REACHED means the last waypoint is
 *     reached: the last item's, or the one before a final LAND/RTL (reference §7.2)
 */
public record FlightPlan(List<PlanWaypoint> waypoints, int finalSeq) {

    /** Checks there is at least a take-off point and the sequence numbers never decrease. */
    public FlightPlan {
        waypoints = List.copyOf(waypoints);
        if (waypoints.isEmpty()) {
            throw new IllegalArgumentException("a flight plan needs at least one point");
        }
        for (int i = 1; i < waypoints.size(); i++) {
            if (waypoints.get(i).seq() < waypoints.get(i - 1).seq()) {
                throw new IllegalArgumentException("waypoint sequence numbers must not decrease: "
                        + waypoints.get(i - 1).seq() + " then " + waypoints.get(i).seq());
            }
        }
    }

    /** Returns the number of points, the take-off point included. */
    public int size() {
        return waypoints.size();
    }

    /** Returns the position of point {@code index}. */
    public UtmPoint point(int index) {
        return waypoints.get(index).point();
    }

    /** Returns the position of the last waypoint. */
    public UtmPoint lastPoint() {
        return point(waypoints.size() - 1);
    }

    /**
     * Returns posNext, the index of the waypoint the UAV flies toward after the
     * MISSION_ITEM_REACHED of {@code lastReachedSeq}: 1 + the index of the last waypoint of
     * that seq (reference §4 step 5, which looks for the first seq at least
     * {@code lastReachedSeq}; the last of several points of one item, a circle, is where the
     * item ends). An item that has no point of its own (a NAV_DELAY, or a DO item, which
     * ArduCopter 4 reports too) is reached once the item before it is: the UAV then flies toward
     * the first waypoint after it, whose index is returned. {@link #size()} once the last
     * waypoint is reached; -1 if no waypoint qualifies.
     */
    public int nextIndex(int lastReachedSeq) {
        for (int i = 0; i < waypoints.size(); i++) {
            int seq = waypoints.get(i).seq();
            if (seq == lastReachedSeq) {
                while (i + 1 < waypoints.size() && waypoints.get(i + 1).seq() == seq) {
                    i++;
                }
                return i + 1;
            }
            if (seq > lastReachedSeq) {
                // Before the first point the UAV is at the take-off point (reference: 1).
                return Math.max(i, 1);
            }
        }
        return -1;
    }

    /** Tells whether {@code lastReachedSeq} means the last waypoint has been reached. */
    public boolean isFinished(int lastReachedSeq) {
        return lastReachedSeq >= finalSeq;
    }
}
