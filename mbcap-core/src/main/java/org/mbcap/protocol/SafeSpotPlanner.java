package org.mbcap.protocol;

import java.util.List;
import java.util.Optional;
import org.mbcap.geo.PlanarGeometry;
import org.mbcap.geo.UtmPoint;

/**
 * Decides whether the low-priority UAV stands on the high-priority UAV's path and, if so,
 * where it must move aside to (paper §4.5, Eq. 3-5, Figs. 9-10; reference §6).
 *
 * <p>The other UAV's path is its Stand-still beacon: its position, then its next waypoints.
 * The own position is pushed, repeatedly, to ds + 0.1 m beside every segment it lies closer
 * than ds to (Eq. 4), to the outer side of a corner if it lies on the inner side within the
 * corner's cut (dc + ds, Fig. 10), and ds + 0.1 m away from every inner waypoint, until no
 * rule moves it. Stateless and thread-safe.
 */
public final class SafeSpotPlanner {

    /** Margin beyond ds where safe spots are placed (reference §1.2: 7.6 m for ds = 7.5 m). */
    public static final double PLACEMENT_MARGIN = 0.1;

    /** Passes after which the rules are taken to push back and forth forever. */
    private static final int MAX_PASSES = 50;
    /** Ring search when the rules do not settle: radius step [m], largest radius [m]. */
    private static final double RING_STEP = 1.0;
    private static final double RING_MAX = 300.0;
    private static final int RING_DIRECTIONS = 72;

    private final double ds;

    /** Creates a planner keeping the safety distance ds of {@code params} (Eq. 5). */
    public SafeSpotPlanner(MbcapParams params) {
        this.ds = params.safetyDistance();
    }

    /**
     * Returns where the UAV at {@code me} must move to, at {@code me}'s altitude, to leave the
     * path {@code otherPath} of a UAV whose planned speed is {@code otherPlannedSpeed}; empty if
     * it may stay where it is, or if the path has fewer than two points (reference §6 step 1:
     * "No information enough to decide where to step aside").
     */
    public Optional<UtmPoint> safeSpot(UtmPoint me, List<UtmPoint> otherPath,
            double otherPlannedSpeed) {
        int n = otherPath.size();
        if (n <= 1) {
            return Optional.empty();
        }
        double[] startTurn = new double[n - 1];
        double[] endTurn = new double[n - 1];
        cornerTurns(otherPath, startTurn, endTurn);
        double dwp = CornerModel.waypointThreshold(otherPlannedSpeed);

        UtmPoint p = me;
        boolean moved = false;
        boolean settled = false;
        for (int pass = 0; pass < MAX_PASSES; pass++) {
            boolean changed = false;
            for (int i = 0; i < n - 1; i++) {
                UtmPoint q = segmentSafe(p, otherPath.get(i), otherPath.get(i + 1),
                        startTurn[i], endTurn[i], dwp, otherPlannedSpeed);
                if (q != null) {
                    p = q;
                    changed = true;
                }
            }
            if (!changed) {
                for (int i = 1; i < n - 1; i++) {
                    UtmPoint q = waypointSafe(p, otherPath.get(i));
                    if (q != null) {
                        p = q;
                        changed = true;
                    }
                }
            }
            if (!changed) {
                settled = true;
                break;
            }
            moved = true;
        }
        if (!settled) {
            // Paths closer together than 2 ds leave no spot between them, and the rules push
            // the UAV from one to the other forever (the reference would loop): take the
            // nearest spot clear of every segment instead.
            p = nearestClearSpot(me, otherPath).orElse(p);
        }
        return moved ? Optional.of(p.withZ(me.z())) : Optional.empty();
    }

    /** Searches rings around {@code me} for the nearest point more than ds from the path. */
    private Optional<UtmPoint> nearestClearSpot(UtmPoint me, List<UtmPoint> path) {
        for (double r = ds + PLACEMENT_MARGIN; r <= RING_MAX; r += RING_STEP) {
            UtmPoint best = null;
            double bestClearance = 0;
            for (int k = 0; k < RING_DIRECTIONS; k++) {
                double angle = 2 * Math.PI * k / RING_DIRECTIONS;
                UtmPoint c = new UtmPoint(me.x() + r * Math.cos(angle),
                        me.y() + r * Math.sin(angle), me.z());
                double clearance = clearance(c, path);
                if (clearance > ds && clearance > bestClearance) {
                    best = c;
                    bestClearance = clearance;
                }
            }
            if (best != null) {
                return Optional.of(best);
            }
        }
        return Optional.empty();
    }

    private static double clearance(UtmPoint p, List<UtmPoint> path) {
        double min = Double.POSITIVE_INFINITY;
        for (int i = 0; i + 1 < path.size(); i++) {
            min = Math.min(min, PlanarGeometry.distanceToSegment(p, path.get(i),
                    path.get(i + 1)));
        }
        return min;
    }

    /**
     * Fills the turn at the start and at the end vertex of each segment (reference §6 step 3):
     * 0 at the path's ends and next to zero-length segments.
     */
    private static void cornerTurns(List<UtmPoint> path, double[] startTurn, double[] endTurn) {
        for (int i = 0; i + 2 < path.size(); i++) {
            UtmPoint a = path.get(i);
            UtmPoint b = path.get(i + 1);
            UtmPoint c = path.get(i + 2);
            if (a.distance2d(b) == 0 || b.distance2d(c) == 0) {
                continue;
            }
            double turn = PlanarGeometry.signedTurn(a, b, c);
            endTurn[i] = turn;
            startTurn[i + 1] = turn;
        }
    }

    /**
     * Returns where {@code p} must go to be safe from segment {@code a -> b}, or null if it
     * need not move: paper Eq. 3-4, plus the corner rule of Fig. 10.
     */
    private UtmPoint segmentSafe(UtmPoint p, UtmPoint a, UtmPoint b, double turnAtA,
            double turnAtB, double dwp, double speed) {
        double t = PlanarGeometry.lineParameter(p, a, b);
        if (a.distance2d(b) == 0 || t < 0 || t > 1) {
            return null;  // the foot of the perpendicular falls outside the segment
        }
        UtmPoint foot = PlanarGeometry.footOnLine(p, a, b);
        double side = PlanarGeometry.sideOf(p, a, b);
        double dist = p.distance2d(foot);
        double toA = foot.distance2d(a);
        double toB = foot.distance2d(b);
        boolean flip;
        if (toA <= toB) {
            flip = toA < dwp && onInnerSide(side, turnAtA)
                    && dist < CornerModel.cornerDeviation(speed, turnAtA) + ds;
        } else {
            flip = toB < dwp && onInnerSide(side, turnAtB)
                    && dist < CornerModel.cornerDeviation(speed, turnAtB) + ds;
        }
        if (!flip && dist > ds) {
            return null;
        }
        double sign = side > 0 ? 1 : -1;
        if (flip) {
            sign = -sign;
        }
        double len = a.distance2d(b);
        double nx = -(b.y() - a.y()) / len;  // left normal of a -> b
        double ny = (b.x() - a.x()) / len;
        double offset = sign * (ds + PLACEMENT_MARGIN);
        return new UtmPoint(foot.x() + nx * offset, foot.y() + ny * offset, p.z());
    }

    /**
     * Tells whether a point on side {@code side} of a segment lies inside a corner turning by
     * {@code turn} (reference §6: only turns up to pi/2 are curved).
     */
    private static boolean onInnerSide(double side, double turn) {
        return (side > 0 && turn > 0 && turn <= Math.PI / 2)
                || (side < 0 && turn < 0 && turn >= -Math.PI / 2);
    }

    /** Returns {@code p} pushed radially to ds + 0.1 m from waypoint {@code w}, or null. */
    private UtmPoint waypointSafe(UtmPoint p, UtmPoint w) {
        double d = p.distance2d(w);
        if (d > ds) {
            return null;
        }
        double r = ds + PLACEMENT_MARGIN;
        if (d == 0) {
            return new UtmPoint(w.x(), w.y() + r, p.z());
        }
        double f = r / d;
        return new UtmPoint(w.x() + (p.x() - w.x()) * f, w.y() + (p.y() - w.y()) * f, p.z());
    }
}
