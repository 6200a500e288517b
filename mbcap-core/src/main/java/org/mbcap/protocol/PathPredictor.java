package org.mbcap.protocol;

import java.util.ArrayList;
import java.util.List;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.PlanarGeometry;
import org.mbcap.geo.UtmPoint;
import org.mbcap.mission.FlightPlan;

/**
 * Predicts where a UAV will be, one point every {@code hopTime} seconds, for its beacon
 * (paper §4.3-4.4; reference §4). What is predicted depends on the protocol state:
 *
 * <ul>
 *   <li>Go on please: the position and the risk point;
 *   <li>below the minimum speed (except in Stand still): the position only;
 *   <li>Moving aside: points toward the safe spot;
 *   <li>Stand still: the position and the waypoints still to fly, up to 400 m (+1);
 *   <li>near the mission's end, or braking harder than the threshold: the position only;
 *   <li>otherwise (Normal, Overtaking): points along the remaining mission at constant speed
 *       or constant acceleration, for the look-ahead of Eq. 2.
 * </ul>
 *
 * <p>Differs from ArduSim (reference Decision 4): constant-speed points keep their spacing
 * across a vertex, and a Go-on-please prediction without a known risk point is the position
 * alone (no (0,0,0) filler). Also, an accelerating UAV is predicted to accelerate only up to
 * its planned speed, which the autopilot never exceeds (WPNAV_SPEED): ArduSim extrapolates the
 * acceleration over the whole horizon, so a UAV leaving its take-off at 2.5 m/s² predicts
 * itself 750 m further along over MBCAP-i's 25 s, and stops for UAVs it would never meet.
 * Stateless and thread-safe.
 */
public final class PathPredictor {

    private final MbcapParams params;
    private final FlightPlan plan;
    private final double plannedSpeed;

    /** Creates a predictor along {@code plan} for a UAV planned to fly at {@code plannedSpeed}. */
    public PathPredictor(MbcapParams params, FlightPlan plan, double plannedSpeed) {
        this.params = params;
        this.plan = plan;
        this.plannedSpeed = plannedSpeed;
    }

    /**
     * Returns the predicted points for motion {@code m} in status {@code status}: the first is
     * the current (or projected) position at {@code m.timeNanos()}, point k is k hops later.
     * Empty when the mission target cannot be located (the beacon is then not sent).
     */
    public List<UtmPoint> predict(MotionState m, ProtocolStatus status) {
        UtmPoint here = m.position();
        double v = m.speed();
        ProtocolState state = status.state();
        if (state == ProtocolState.GO_ON_PLEASE) {
            return status.riskPoint().map(r -> List.of(here, r)).orElse(List.of(here));
        }
        if (v < params.minSpeed() && state != ProtocolState.STAND_STILL) {
            return List.of(here);
        }
        if (state == ProtocolState.MOVING_ASIDE && status.safeSpot().isPresent()) {
            return towardSafeSpot(here, v, status.safeSpot().get());
        }
        int next = plan.nextIndex(m.telemetry().lastReachedSeq());
        if (next < 0) {
            return List.of();
        }
        if (state == ProtocolState.STAND_STILL) {
            return remainingWaypoints(here, next);
        }
        if (next >= plan.size()) {
            next = plan.size() - 1;
            if (here.distance2d(plan.point(next)) <= params.missionEndDistance()) {
                return List.of(here);
            }
        }
        return alongMission(m, status.projectPath(), next);
    }

    /** Points toward the safe spot, at the current altitude (reference §4 step 4). */
    private List<UtmPoint> towardSafeSpot(UtmPoint here, double v, UtmPoint spot) {
        double length = here.distance2d(spot);
        double step = v * params.hopTime();
        int count = (int) Math.min(Math.ceil(length / step),
                Math.ceil(params.lookAheadDistance(v) / step));
        count = Math.max(1, Math.min(count, Beacon.MAX_POINTS));
        List<UtmPoint> out = new ArrayList<>(count);
        out.add(here);
        UtmPoint flat = spot.withZ(here.z());
        for (int i = 1; i < count; i++) {
            out.add(here.interpolate(flat, i * step / length));
        }
        return out;
    }

    /**
     * The position, then the waypoints from {@code next} on while they lie within the
     * waypoint horizon, plus the first one beyond it (reference §4 step 6, paper §4.4 "Fewer
     * waypoints per beacon in the Stand still state").
     */
    private List<UtmPoint> remainingWaypoints(UtmPoint here, int next) {
        List<UtmPoint> out = new ArrayList<>();
        out.add(here);
        for (int i = next; i < plan.size() && out.size() < Beacon.MAX_POINTS; i++) {
            UtmPoint wp = plan.point(i);
            out.add(wp);
            if (here.distance2d(wp) > params.maxWaypointDistance()) {
                break;
            }
        }
        return out;
    }

    /** The general case (reference §4 step 8). */
    private List<UtmPoint> alongMission(MotionState m, boolean projectPath, int next) {
        UtmPoint here = m.position();
        double v = m.speed();
        double a = m.acceleration();
        UtmPoint first = here;
        if (projectPath && next >= 2) {
            UtmPoint w1 = plan.point(next - 2);
            UtmPoint w2 = plan.point(next - 1);
            UtmPoint w3 = plan.point(next);
            // MISSION_ITEM_REACHED comes before the corner is passed, as ArduCopter cuts it:
            // until the UAV moves away from W2 it is still on the segment W1-W2.
            if (m.isMovingAwayFrom(w2)) {
                first = PlanarGeometry.footOnLine(here, w2, w3).withZ(here.z());
            } else {
                first = PlanarGeometry.footOnLine(here, w1, w2).withZ(here.z());
                next = next - 1;
            }
        }
        int n = params.predictedPointsAfterFirst(v);
        List<UtmPoint> out = new ArrayList<>(n + 1);
        out.add(first);
        if (n == 0 || a < params.brakingThreshold()) {
            return out;  // braking: only the position (paper §4.4 "Braking awareness")
        }
        double hop = params.hopTime();
        double horizon = n * hop;
        double cap = Math.max(v, plannedSpeed);
        double total = travelled(v, a, cap, horizon);
        RouteWalker route = new RouteWalker(first, next);
        double previous = 0;
        for (int k = 1; k <= n; k++) {
            double t = k * hop;
            double s = travelled(v, a, cap, t);
            // Constant acceleration up to D = s(T); a decelerating UAV is not predicted to
            // turn back (the reference stops at the first time s reaches D).
            if (s > total + 1e-9 || s < previous) {
                break;
            }
            UtmPoint p = route.pointAt(s);
            if (p == null) {
                break;  // past the last waypoint
            }
            out.add(p);
            previous = s;
        }
        return out;
    }

    /**
     * Returns the distance covered in {@code t} seconds from speed {@code v} at constant
     * acceleration {@code a}, the speed held once it reaches {@code cap} (a > 0).
     */
    private static double travelled(double v, double a, double cap, double t) {
        if (a > 0) {
            double tCap = (cap - v) / a;
            if (t > tCap) {
                return v * tCap + 0.5 * a * tCap * tCap + cap * (t - tCap);
            }
        }
        return v * t + 0.5 * a * t * t;
    }

    /** Walks the polyline first, plan[next], plan[next+1], ... by arc length, forward only. */
    private final class RouteWalker {
        private UtmPoint from;
        private int to;
        private double fromArc;

        RouteWalker(UtmPoint first, int next) {
            this.from = first;
            this.to = next;
            this.fromArc = 0;
        }

        /** Returns the point at arc length {@code s} >= the last asked, or null past the end. */
        UtmPoint pointAt(double s) {
            while (to < plan.size()) {
                UtmPoint end = plan.point(to);
                double len = from.distance2d(end);
                if (s <= fromArc + len) {
                    double f = len == 0 ? 0 : (s - fromArc) / len;
                    return from.interpolate(end, f);
                }
                fromArc += len;
                from = end;
                to++;
            }
            return null;
        }
    }
}
