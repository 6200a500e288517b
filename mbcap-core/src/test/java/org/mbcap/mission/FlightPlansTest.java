package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.io.StringReader;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;

/** Reference §9.3: the simplified mission the prediction follows. */
class FlightPlansTest {

    private static final UtmProjection ZONE_30 = UtmProjection.of(30, true);

    @Test
    void theSampleMissionKeepsEveryPositionAndEndsBeforeItsLanding() throws Exception {
        Mission m = QgcWplReader.read(Path.of("src/test/resources/missions/quad.waypoints"));
        FlightPlan plan = FlightPlans.from(m, ZONE_30, 0, 15);
        // take-off (seq 1) and waypoints 2..6; the LAND at seq 7 has no coordinates.
        assertThat(plan.waypoints()).extracting(PlanWaypoint::seq)
                .containsExactly(1, 2, 3, 4, 5, 6);
        assertThat(plan.finalSeq()).isEqualTo(6);
        assertThat(plan.isFinished(5)).isFalse();
        assertThat(plan.isFinished(6)).isTrue();
        UtmPoint takeoff = plan.point(0);
        assertThat(takeoff.z()).isEqualTo(20);
        assertThat(takeoff).isEqualTo(ZONE_30.toUtm(new GeoPoint(39.482594, -0.346265, 20)));
        assertThat(plan.point(3).z()).isEqualTo(25);  // frame 0: AMSL minus reference 0
    }

    @Test
    void altitudesBecomeMetresAboveTheReference() throws Exception {
        String wpl = String.join("\n", "QGC WPL 110",
                "0\t1\t0\t16\t0\t0\t0\t0\t39.48\t-0.34\t100\t1",
                "1\t0\t3\t22\t0\t0\t0\t0\t39.48\t-0.34\t20\t1",
                "2\t0\t3\t16\t0\t0\t0\t0\t39.481\t-0.34\t30\t1",
                "3\t0\t0\t16\t0\t0\t0\t0\t39.482\t-0.34\t150\t1",
                "4\t0\t3\t20\t0\t0\t0\t0\t0\t0\t0\t1");
        Mission m = QgcWplReader.read("inline.waypoints", new StringReader(wpl));
        // Reference altitude 90 m AMSL; home stands 10 m above it.
        FlightPlan plan = FlightPlans.from(m, ZONE_30, 90, 15);
        assertThat(plan.waypoints()).extracting(w -> w.point().z())
                .containsExactly(30.0, 40.0, 60.0, 25.0);
        // RTL flies home: the last point is above home, and the last waypoint is seq 3.
        UtmPoint home = ZONE_30.toUtm(new GeoPoint(39.48, -0.34, 0));
        assertThat(plan.lastPoint().x()).isCloseTo(home.x(), within(1e-9));
        assertThat(plan.waypoints().get(3).seq()).isEqualTo(4);
        assertThat(plan.finalSeq()).isEqualTo(3);
    }

    @Test
    void aLandingWithCoordinatesIsTheLastPoint() {
        Mission m = new Mission(List.of(
                MissionItem.of(MissionCommand.TAKEOFF, MissionFrame.GLOBAL_RELATIVE_ALT,
                        new GeoPoint(39.48, -0.34, 20)),
                MissionItem.of(MissionCommand.WAYPOINT, MissionFrame.GLOBAL_RELATIVE_ALT,
                        new GeoPoint(39.49, -0.34, 20)),
                MissionItem.of(MissionCommand.LAND, MissionFrame.GLOBAL_RELATIVE_ALT,
                        new GeoPoint(39.50, -0.34, 0))));
        FlightPlan plan = FlightPlans.from(m, ZONE_30, 0, 15);
        assertThat(plan.size()).isEqualTo(3);
        assertThat(plan.finalSeq()).isEqualTo(2);
    }
}
