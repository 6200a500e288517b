package org.mbcap.protocol;

import java.util.List;
import java.util.Optional;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.HeardBeacon;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.UtmPoint;

/**
 * Decides whether the own prediction and another UAV's beacon meet in space and time (paper
 * §4.4; reference §5): two points clash when they are less than {@code riskDistance} apart
 * horizontally and {@code riskAltitudeDifference} vertically, and, when both UAVs fly in
 * Normal above the minimum speed with more than one point, predicted for instants less than
 * {@code riskTimeWindow} apart.
 *
 * <p>Against a UAV in Stand still or Go on please only its current position counts (§4.4,
 * "Short-term position status"); against a landing UAV there is never a risk (§4.4, "Risk
 * detection during landing disabled"). MBCAP-e+ ({@link PlusRules}) adds three cases: a landing
 * UAV's position is a risk while it is near the own altitude, a UAV braking for another
 * (Normal, dealing with someone) is checked without the time window, and a UAV in Go on
 * please is an obstacle of radius ds. Stateless and
 * thread-safe; a time-checked comparison costs O(n), not O(n·m).
 */
public final class RiskDetector {

    private final MbcapParams params;

    /** Creates a detector with the thresholds of {@code params}. */
    public RiskDetector(MbcapParams params) {
        this.params = params;
    }

    /**
     * The own prediction's bounding box widened by the risk distance: no point outside it can
     * clash with the prediction. Computed once per check cycle, not once per neighbour.
     */
    public record Reach(double minX, double maxX, double minY, double maxY) {

        /** Tells whether some point of {@code h} may lie inside: false means none does. */
        boolean mayMeet(HeardBeacon h) {
            return h.mayMeet(minX, maxX, minY, maxY);
        }

        /** Tells whether some of the first {@code count} points lie inside. */
        boolean containsAny(List<UtmPoint> points, int count) {
            for (int j = 0; j < count; j++) {
                UtmPoint q = points.get(j);
                if (q.x() > minX && q.x() < maxX && q.y() > minY && q.y() < maxY) {
                    return true;
                }
            }
            return false;
        }
    }

    /** Returns the reach of {@code own}: where another UAV's point could clash with it. */
    public Reach reach(OwnPrediction own) {
        double r = params.riskDistance();
        double minX = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY;
        double minY = Double.POSITIVE_INFINITY;
        double maxY = Double.NEGATIVE_INFINITY;
        for (UtmPoint p : own.points()) {
            minX = Math.min(minX, p.x());
            maxX = Math.max(maxX, p.x());
            minY = Math.min(minY, p.y());
            maxY = Math.max(maxY, p.y());
        }
        return new Reach(minX - r, maxX + r, minY - r, maxY + r);
    }

    /**
     * Returns the first own predicted point that clashes with {@code other}'s beacon, scanning
     * own points in order, or empty if none does.
     */
    public Optional<UtmPoint> firstConflict(OwnPrediction own, HeardBeacon other) {
        return firstConflict(own, reach(own), other);
    }

    /** As {@link #firstConflict(OwnPrediction, HeardBeacon)}, with the own reach given. */
    public Optional<UtmPoint> firstConflict(OwnPrediction own, Reach reach, HeardBeacon other) {
        // The heard beacon's own extent first: most beacons a UAV holds lie far from its
        // reach, and this answers for them without reading the beacon or its points.
        if (!reach.mayMeet(other)) {
            return Optional.empty();
        }
        List<UtmPoint> mine = own.points();
        Beacon b = other.beacon();
        List<UtmPoint> theirs = b.points();
        if (mine.isEmpty() || theirs.isEmpty()) {
            return Optional.empty();
        }
        if (b.landing()) {
            return params.plus().avoidLanding() ? landingConflict(mine, theirs.get(0))
                    : Optional.empty();
        }
        boolean shortTerm = b.state() == ProtocolState.STAND_STILL
                || b.state() == ProtocolState.GO_ON_PLEASE;
        int theirCount = shortTerm ? 1 : theirs.size();
        if (!reach.containsAny(theirs, theirCount)) {
            return Optional.empty();
        }
        boolean checkTime = b.state() == ProtocolState.NORMAL
                && b.speed() >= params.minSpeed() && theirs.size() > 1
                && own.speed() >= params.minSpeed() && mine.size() > 1
                && !(params.plus().stoppedIsObstacle() && b.idAvoiding() != Beacon.NO_UAV);
        if (checkTime) {
            return timedConflict(own, other, theirCount);
        }
        if (params.plus().stoppedIsObstacle() && b.state() == ProtocolState.GO_ON_PLEASE) {
            return obstacleConflict(mine, theirs.get(0));
        }
        for (UtmPoint p : mine) {
            for (int j = 0; j < theirCount; j++) {
                if (clash(p, theirs.get(j))) {
                    return Optional.of(p);
                }
            }
        }
        return Optional.empty();
    }

    /**
     * MBCAP-e+ ({@link PlusRules#stoppedIsObstacle}): the first own point closer than ds (Eq.
     * 5) horizontally, and within the risk altitude difference, to a UAV holding in Go on
     * please at {@code at}. It holds a spot ds off someone's path (§4.5), so ds, the margin
     * Eq. 5 gives a UAV passing one that stands still, is the margin to pass it by.
     */
    private Optional<UtmPoint> obstacleConflict(List<UtmPoint> mine, UtmPoint at) {
        double ds = params.safetyDistance();
        for (UtmPoint p : mine) {
            if (Math.abs(p.z() - at.z()) < params.riskAltitudeDifference()
                    && p.distance2d(at) < ds) {
                return Optional.of(p);
            }
        }
        return Optional.empty();
    }

    /** Pairs only the points whose predicted instants are less than the window apart. */
    private Optional<UtmPoint> timedConflict(OwnPrediction own, HeardBeacon other,
            int theirCount) {
        long hop = params.hopNanos();
        long window = MbcapParams.nanos(params.riskTimeWindow());
        long offset = own.captureNanos() - other.dataTimeNanos();
        List<UtmPoint> mine = own.points();
        List<UtmPoint> theirs = other.beacon().points();
        for (int i = 0; i < mine.size(); i++) {
            long ti = offset + i * hop;  // own instant i, on the other's time base
            int jFrom = (int) Math.max(0, Math.floorDiv(ti - window, hop));
            int jTo = (int) Math.min(theirCount - 1L, Math.floorDiv(ti + window, hop) + 1);
            for (int j = jFrom; j <= jTo; j++) {
                if (Math.abs(ti - j * hop) < window && clash(mine.get(i), theirs.get(j))) {
                    return Optional.of(mine.get(i));
                }
            }
        }
        return Optional.empty();
    }

    /**
     * MBCAP-e+ ({@link PlusRules#avoidLanding}): the first own point closer than ds (Eq. 5)
     * to a landing UAV's current position {@code at}, counted only while it is within the
     * landing clearance of that point's altitude (a UAV that has come down, or landed, is no
     * risk). It stands still, so ds, the margin a UAV that moved aside keeps, is enough.
     */
    private Optional<UtmPoint> landingConflict(List<UtmPoint> mine, UtmPoint at) {
        double clearance = params.plus().landingClearance();
        double ds = params.safetyDistance();
        for (UtmPoint p : mine) {
            if (Math.abs(p.z() - at.z()) < clearance && p.distance2d(at) < ds) {
                return Optional.of(p);
            }
        }
        return Optional.empty();
    }

    private boolean clash(UtmPoint p, UtmPoint q) {
        double dx = p.x() - q.x();
        double dy = p.y() - q.y();
        double r = params.riskDistance();
        return dx * dx + dy * dy < r * r
                && Math.abs(p.z() - q.z()) < params.riskAltitudeDifference();
    }
}
