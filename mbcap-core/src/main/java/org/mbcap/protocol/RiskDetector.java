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
 * detection during landing disabled"). Stateless and thread-safe; a time-checked comparison
 * costs O(n), not O(n·m).
 */
public final class RiskDetector {

    private final MbcapParams params;

    /** Creates a detector with the thresholds of {@code params}. */
    public RiskDetector(MbcapParams params) {
        this.params = params;
    }

    /**
     * Returns the first own predicted point that clashes with {@code other}'s beacon, scanning
     * own points in order, or empty if none does.
     */
    public Optional<UtmPoint> firstConflict(OwnPrediction own, HeardBeacon other) {
        List<UtmPoint> mine = own.points();
        Beacon b = other.beacon();
        List<UtmPoint> theirs = b.points();
        if (b.landing() || mine.isEmpty() || theirs.isEmpty()) {
            return Optional.empty();
        }
        boolean shortTerm = b.state() == ProtocolState.STAND_STILL
                || b.state() == ProtocolState.GO_ON_PLEASE;
        int theirCount = shortTerm ? 1 : theirs.size();
        if (!boxesMayMeet(mine, mine.size(), theirs, theirCount)) {
            return Optional.empty();
        }
        boolean checkTime = b.state() == ProtocolState.NORMAL
                && b.speed() >= params.minSpeed() && theirs.size() > 1
                && own.speed() >= params.minSpeed() && mine.size() > 1;
        if (checkTime) {
            return timedConflict(own, other, theirCount);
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

    private boolean clash(UtmPoint p, UtmPoint q) {
        return p.distance2d(q) < params.riskDistance()
                && Math.abs(p.z() - q.z()) < params.riskAltitudeDifference();
    }

    /** Quick reject: the bounding boxes, widened by the risk distance, do not overlap. */
    private boolean boxesMayMeet(List<UtmPoint> a, int na, List<UtmPoint> b, int nb) {
        double r = params.riskDistance();
        double aMinX = Double.POSITIVE_INFINITY;
        double aMaxX = Double.NEGATIVE_INFINITY;
        double aMinY = Double.POSITIVE_INFINITY;
        double aMaxY = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < na; i++) {
            UtmPoint p = a.get(i);
            aMinX = Math.min(aMinX, p.x());
            aMaxX = Math.max(aMaxX, p.x());
            aMinY = Math.min(aMinY, p.y());
            aMaxY = Math.max(aMaxY, p.y());
        }
        for (int j = 0; j < nb; j++) {
            UtmPoint q = b.get(j);
            if (q.x() > aMinX - r && q.x() < aMaxX + r && q.y() > aMinY - r
                    && q.y() < aMaxY + r) {
                return true;
            }
        }
        return false;
    }
}
