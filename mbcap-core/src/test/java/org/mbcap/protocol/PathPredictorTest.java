package org.mbcap.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.mbcap.protocol.Fixtures.at;
import static org.mbcap.protocol.Fixtures.motion;
import static org.mbcap.protocol.Fixtures.plan;

import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.PlanarGeometry;
import org.mbcap.geo.UtmPoint;
import org.mbcap.mission.FlightPlan;

/** Every case of reference §4 (paper §4.3-4.4). */
class PathPredictorTest {

    private static final MbcapParams E = MbcapParams.MBCAP_E;
    /** Take-off at the origin, then 2 km east, then 2 km north. */
    private static final FlightPlan EAST_THEN_NORTH = plan(at(0, 0), at(2000, 0),
            at(2000, 2000));

    private static ProtocolStatus status(ProtocolState s) {
        return new ProtocolStatus(s, 0, Beacon.NO_UAV, Optional.empty(), Optional.empty(), true);
    }

    private static List<UtmPoint> predict(FlightPlan plan, MotionState m, ProtocolStatus s) {
        return new PathPredictor(E, plan, 15).predict(m, s);
    }

    @ParameterizedTest(name = "{0} m/s")
    @CsvSource({"1", "5", "10", "15"})
    void straightAtConstantSpeedEveryPointIsOnThePathHalfASecondApart(double v) {
        MotionState m = motion(0, at(100, 0), v, 0, 1);
        List<UtmPoint> pts = predict(EAST_THEN_NORTH, m, status(ProtocolState.NORMAL));
        assertThat(pts).hasSize(E.predictedPointsAfterFirst(v) + 1);
        for (int k = 0; k < pts.size(); k++) {
            UtmPoint p = pts.get(k);
            assertThat(p.y()).isCloseTo(Fixtures.Y0, within(1e-9));  // on the path
            assertThat(p.x() - Fixtures.X0).isCloseTo(100 + v * 0.5 * k, within(1e-9));
            assertThat(p.z()).isCloseTo(30, within(1e-9));
        }
    }

    @Test
    void constantSpeedKeepsItsSpacingAcrossAVertex() {
        // 10 m/s, 30 m before the corner: 11 points of 5 m, the last 20 m north of it.
        MotionState m = motion(0, at(1970, 0), 10, 0, 1);
        List<UtmPoint> pts = predict(EAST_THEN_NORTH, m, status(ProtocolState.NORMAL));
        assertThat(pts).hasSize(12);
        UtmPoint last = pts.get(11);
        assertThat(last.x() - Fixtures.X0).isCloseTo(2000, within(1e-9));
        assertThat(last.y() - Fixtures.Y0).isCloseTo(55 - 30, within(1e-9));
        for (int k = 1; k < pts.size(); k++) {
            double arc = pathLength(pts.get(k - 1), pts.get(k), at(2000, 0));
            assertThat(arc).isCloseTo(5.0, within(1e-9));
        }
    }

    @Test
    void constantAccelerationSpacesPointsByTheQuadratic() {
        double v = 5;
        double a = 1.0;
        MotionState m = motion(0, at(100, 0), v, a, 1);
        List<UtmPoint> pts = predict(EAST_THEN_NORTH, m, status(ProtocolState.NORMAL));
        assertThat(pts).hasSize(E.predictedPointsAfterFirst(v) + 1);
        for (int k = 1; k < pts.size(); k++) {
            double t = 0.5 * k;
            assertThat(pts.get(k).x() - Fixtures.X0).isCloseTo(100 + v * t + a * t * t / 2,
                    within(1e-9));
        }
    }

    @Test
    void accelerationIsPredictedOnlyUpToThePlannedSpeed() {
        // 5 m/s, accelerating at 2 m/s², planned 8 m/s: 8 m/s reached after 1.5 s.
        MotionState m = motion(0, at(100, 0), 5, 2.0, 1);
        List<UtmPoint> pts = new PathPredictor(E, EAST_THEN_NORTH, 8).predict(m,
                status(ProtocolState.NORMAL));
        assertThat(pts).hasSize(E.predictedPointsAfterFirst(5) + 1);
        assertThat(pts.get(2).x() - Fixtures.X0).isCloseTo(100 + 5 + 1, within(1e-9));
        double at3s = 5 * 1.5 + 0.5 * 2 * 1.5 * 1.5 + 8 * 1.5;  // 1.5 s accelerating, then 8 m/s
        assertThat(pts.get(6).x() - Fixtures.X0).isCloseTo(100 + at3s, within(1e-9));
        assertThat(pts.get(7).distance2d(pts.get(6))).isCloseTo(8 * 0.5, within(1e-9));
    }

    @Test
    void brakingHarderThanTheThresholdSendsOnlyThePosition() {
        MotionState m = motion(0, at(100, 0), 8, -0.61, 1);
        assertThat(predict(EAST_THEN_NORTH, m, status(ProtocolState.NORMAL)))
                .containsExactly(at(100, 0));
    }

    @Test
    void belowTheMinimumSpeedSendsOnlyThePosition() {
        MotionState m = motion(0, at(100, 0), 0.9, 0, 1);
        assertThat(predict(EAST_THEN_NORTH, m, status(ProtocolState.NORMAL)))
                .containsExactly(at(100, 0));
        assertThat(predict(EAST_THEN_NORTH, m, status(ProtocolState.OVERTAKING)))
                .containsExactly(at(100, 0));
    }

    @Test
    void goOnPleaseSendsThePositionAndTheRiskPoint() {
        MotionState m = motion(0, at(100, 0), 0, 0, 1);
        ProtocolStatus withRisk = new ProtocolStatus(ProtocolState.GO_ON_PLEASE, 0, 7,
                Optional.of(at(150, 0)), Optional.empty(), true);
        assertThat(predict(EAST_THEN_NORTH, m, withRisk)).containsExactly(at(100, 0),
                at(150, 0));
        // Without a known risk point: the position alone, no (0,0,0) filler (Decision 4).
        assertThat(predict(EAST_THEN_NORTH, m, status(ProtocolState.GO_ON_PLEASE)))
                .containsExactly(at(100, 0));
    }

    @Test
    void movingAsideSendsPointsTowardTheSafeSpotAtTheCurrentAltitude() {
        MotionState m = motion(0, at(100, 0), 2, 0, 1);
        ProtocolStatus s = new ProtocolStatus(ProtocolState.MOVING_ASIDE, 0, 7,
                Optional.empty(), Optional.of(at(100, 7.6, 40)), true);
        List<UtmPoint> pts = predict(EAST_THEN_NORTH, m, s);
        // L = 7.6 m, step = 1 m: min(ceil(7.6), ceil(d(2) = 13.6)) = 8 points.
        assertThat(pts).hasSize(8);
        for (int i = 0; i < pts.size(); i++) {
            assertThat(pts.get(i)).isEqualTo(at(100, i, 30));
        }
    }

    @Test
    void standStillSendsTheWaypointsWithin400MetresAndOneMore() {
        FlightPlan zigzag = plan(at(0, 0), at(100, 0), at(200, 0), at(300, 0), at(500, 0),
                at(700, 0), at(900, 0));
        MotionState m = motion(0, at(50, 0), 0.2, 0, 1);
        List<UtmPoint> pts = predict(zigzag, m, status(ProtocolState.STAND_STILL));
        // 100, 200, 300 lie within 400 m of x = 50; 500 is 450 m away: the first beyond.
        assertThat(pts).containsExactly(at(50, 0), at(100, 0), at(200, 0), at(300, 0),
                at(500, 0));
    }

    @Test
    void standStillNeverSendsMoreThanFiftyNinePoints() {
        UtmPoint[] many = new UtmPoint[80];
        for (int i = 0; i < many.length; i++) {
            many[i] = at(i, 0);
        }
        MotionState m = motion(0, at(0, 0), 0, 0, 1);
        assertThat(predict(plan(many), m, status(ProtocolState.STAND_STILL)))
                .hasSize(Beacon.MAX_POINTS);
    }

    @Test
    void nearTheLastWaypointOnlyThePositionIsSent() {
        MotionState m = motion(0, at(2000, 1998.5), 3, 0, 3);
        assertThat(predict(EAST_THEN_NORTH, m, status(ProtocolState.NORMAL)))
                .containsExactly(at(2000, 1998.5));
    }

    @Test
    void pointsStopAtTheEndOfTheMission() {
        MotionState m = motion(0, at(2000, 1980), 10, 0, 2, at(2000, 1970), at(2000, 1975));
        List<UtmPoint> pts = predict(EAST_THEN_NORTH, m, status(ProtocolState.NORMAL));
        // 20 m left at 5 m per hop: the position and 4 points, the last on the waypoint.
        assertThat(pts).hasSize(5);
        assertThat(pts.get(4)).isEqualTo(at(2000, 2000));
    }

    @Test
    void afterAWaypointIsReachedThePositionIsProjectedOntoTheNextSegment() {
        // Waypoint 2 (the corner) reached, corner cut: the UAV is 3 m inside, moving away.
        MotionState m = motion(0, at(1997, 10), 10, 0, 2, at(1999, 3), at(1998, 6));
        List<UtmPoint> pts = predict(EAST_THEN_NORTH, m, status(ProtocolState.NORMAL));
        assertThat(pts.get(0)).isEqualTo(at(2000, 10));
        assertThat(pts.get(1)).isEqualTo(at(2000, 15));
    }

    @Test
    void reachedButNotYetMovingAwayIsProjectedOntoTheSegmentItStillFlies() {
        // MISSION_ITEM_REACHED came 6 m before the corner: still approaching it.
        MotionState m = motion(0, at(1994, 1), 10, 0, 2, at(1984, 1), at(1989, 1));
        List<UtmPoint> pts = predict(EAST_THEN_NORTH, m, status(ProtocolState.NORMAL));
        assertThat(pts.get(0)).isEqualTo(at(1994, 0));
        assertThat(pts.get(1)).isEqualTo(at(1999, 0));
        assertThat(pts.get(2).x()).isCloseTo(Fixtures.X0 + 2000, within(1e-9));
        assertThat(pts.get(2).y()).isCloseTo(Fixtures.Y0 + 4, within(1e-9));
    }

    @Test
    void projectionIsOffAfterMovingAside() {
        MotionState m = motion(0, at(1997, 10), 10, 0, 2, at(1999, 3), at(1998, 6));
        ProtocolStatus noProjection = new ProtocolStatus(ProtocolState.NORMAL, 0,
                Beacon.NO_UAV, Optional.empty(), Optional.empty(), false);
        assertThat(predict(EAST_THEN_NORTH, m, noProjection).get(0)).isEqualTo(at(1997, 10));
    }

    @Test
    void aWaypointThatCannotBeLocatedGivesNoPrediction() {
        MotionState m = motion(0, at(100, 0), 10, 0, 9);
        assertThat(predict(EAST_THEN_NORTH, m, status(ProtocolState.NORMAL))).isEmpty();
    }

    @Test
    void mbcapIPredictsFiftyPoints() {
        MotionState m = motion(0, at(0, 0), 10, 0, 1);
        List<UtmPoint> pts = new PathPredictor(MbcapParams.MBCAP_I, EAST_THEN_NORTH, 10)
                .predict(m, status(ProtocolState.NORMAL));
        assertThat(pts).hasSize(50);
        assertThat(pts.get(49).x() - Fixtures.X0).isCloseTo(245, within(1e-9));
    }

    /** Distance along the route between two points, passing the corner if they straddle it. */
    private static double pathLength(UtmPoint a, UtmPoint b, UtmPoint corner) {
        boolean aBefore = a.y() - Fixtures.Y0 < 1e-9 && a.x() <= corner.x();
        boolean bAfter = b.x() >= corner.x() - 1e-9 && b.y() > corner.y();
        if (aBefore && bAfter && PlanarGeometry.distanceToSegment(corner, a, b) > 1e-9) {
            return a.distance2d(corner) + corner.distance2d(b);
        }
        return a.distance2d(b);
    }
}
