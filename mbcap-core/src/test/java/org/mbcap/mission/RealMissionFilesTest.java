package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import java.util.List;
import java.util.OptionalDouble;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;

/**
 * Reads the mission files of {@code missions/real/} (their README says what each is and where
 * it came from): what QGroundControl, Mission Planner and the autopilots' test suites write,
 * not what mbcap writes.
 */
class RealMissionFilesTest {

    private static final double RTL_ALTITUDE = 15;

    /** Each accepted file: its items, its warnings, and the points the protocol predicts by. */
    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', textBlock = """
            qgc-SectionTest.plan | 5 | 1 | 4
            qgc-survey.plan | 70 | 16 | 54
            px4-MC_mission_box.plan | 6 | 0 | 6
            qgc-plan-export-fivemile.kml | 121 | 1 | 121
            qgc-polyline.kml | 9 | 1 | 9
            ardupilot-DO_CHANGE_SPEED-mission.txt | 10 | 0 | 6
            ardupilot-copter_loiterturns_mission.txt | 5 | 0 | 36
            ardupilot-copter_AVC2013_mission.txt | 9 | 1 | 7
            ardupilot-copter_nav_delay.txt | 4 | 0 | 3
            ardupilot-CMAC-copter-navtest.txt | 20 | 0 | 19
            missionplanner-speed-loiter.waypoints | 14 | 1 | 10
            own-corridor-scan.plan | 11 | 4 | 6
            own-loiters.waypoints | 9 | 1 | 22
            own-path.kmz | 3 | 0 | 3
            """)
    void acceptedFileKeepsEveryItemAndWarnsOncePerSkippedOne(String name, int items,
            int warnings, int planPoints) throws Exception {
        Mission mission = MissionFiles.read(file(name));
        assertThat(mission.items()).hasSize(items);
        assertThat(mission.warnings()).hasSize(warnings)
                .allSatisfy(w -> assertThat(w).matches(file(name) + "(!/doc.kml)?:\\d+: .+"));
        long passive = mission.items().stream()
                .filter(i -> i.command().role() == MissionCommand.Role.PASSIVE).count();
        assertThat(mission.warnings().stream().filter(w -> w.contains("moves nothing")))
                .hasSize((int) passive);
        assertThat(plan(mission, OptionalDouble.empty()).size()).isEqualTo(planPoints);
    }

    /** Each refused file: the line and the reason, which says what the protocol cannot do. */
    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', textBlock = """
            qgc-ArduPilotSITL-ArduCopter.plan | 122 | the altitude is null: QGroundControl\
             saves the altitude of a terrain-following item (AltitudeMode 3) only once it has\
             the terrain's height
            ardupilot-CANGPSCopterMission-copter_mission.txt | 12 | command 177 is not\
             supported: DO_JUMP repeats part of the mission
            ardupilot-AUTO_LAND_TO_BRAKE-mission.txt | 9 | command 21 (LAND) is allowed only as\
             the last navigation item
            missionplanner-no-takeoff.waypoints | 3 | the first item after home must be a\
             take-off (command 22), found command 16 (WAYPOINT): ArduCopter refuses to start\
             such a mission on the ground ("Auto: Missing Takeoff Cmd")
            """)
    void refusedFileIsRefusedAtItsLineSayingWhy(String name, int line, String reason) {
        MissionFormatException e = catchThrowableOfType(MissionFormatException.class,
                () -> MissionFiles.read(file(name)));
        assertThat(e).as(name).isNotNull();
        assertThat(e.line()).as(e.getMessage()).isEqualTo(line);
        assertThat(e.reason()).startsWith(reason);
    }

    @Test
    void missionWithoutTakeoffFliesAfterAGuidedTakeoffFromHome() throws Exception {
        Mission mission = MissionFiles.read(file("missionplanner-no-takeoff.waypoints"),
                MissionReadOptions.DEFAULTS.withGuidedTakeoff(true));
        assertThat(mission.startsWithTakeoff()).isFalse();
        FlightPlan plan = plan(mission, OptionalDouble.of(10));
        // The climb at home is seq 0; the first waypoint (seq 1) is 100 m above home.
        assertThat(plan.waypoints().get(0).seq()).isZero();
        assertThat(plan.point(0).z()).isEqualTo(10);
        assertThat(plan.point(1).z()).isEqualTo(100);
        assertThat(plan.nextIndex(0)).isEqualTo(1);
    }

    @Test
    void planSpeedIsHoverSpeedNotTheFixedWingCruiseSpeed() throws Exception {
        assertThat(MissionFiles.read(file("qgc-survey.plan")).plannedSpeed()).contains(5.0);
        assertThat(MissionFiles.read(file("own-corridor-scan.plan")).plannedSpeed())
                .contains(6.0);
        // WPL has no speed of its own.
        assertThat(MissionFiles.read(file("ardupilot-CMAC-copter-navtest.txt")).plannedSpeed())
                .isEmpty();
    }

    @Test
    void surveyBecomesTheItemsQgroundcontrolGeneratedInTheirOrder() throws Exception {
        Mission mission = MissionFiles.read(file("qgc-survey.plan"));
        List<MissionItem> items = mission.items();
        // SET_CAMERA_MODE, the take-off, then the survey: waypoints and camera triggers.
        assertThat(items.get(0).command()).isEqualTo(MissionCommand.SET_CAMERA_MODE);
        assertThat(items.get(1).command()).isEqualTo(MissionCommand.TAKEOFF);
        assertThat(items.get(2).position()).isEqualTo(
                new GeoPoint(25.050475500389055, 121.54852132371296, 50));
        assertThat(items.get(3).command()).isEqualTo(MissionCommand.SET_CAM_TRIGG_DIST);
        assertThat(items.get(3).param1()).isEqualTo(25);
        assertThat(items).last().extracting(MissionItem::command)
                .isEqualTo(MissionCommand.RETURN_TO_LAUNCH);
        assertThat(items.stream().filter(i -> i.command() == MissionCommand.WAYPOINT))
                .hasSize(52);
        assertThat(mission.startsWithTakeoff()).isTrue();
    }

    @Test
    void olderQgroundcontrolItemsTakeTheirPositionFromCoordinate() throws Exception {
        Mission mission = MissionFiles.read(file("qgc-SectionTest.plan"));
        assertThat(mission.items().get(1)).isEqualTo(MissionItem.of(MissionCommand.WAYPOINT,
                MissionFrame.GLOBAL_RELATIVE_ALT, new GeoPoint(47.63369112, -122.08925023, 20)));
        assertThat(mission.items().get(3).command()).isEqualTo(MissionCommand.MOUNT_CONTROL);
        assertThat(mission.endsOnGround()).isFalse();
    }

    @Test
    void qgroundcontrolKmlExportFliesAboveSeaLevelFromHomeOnTheGround() throws Exception {
        Mission mission = MissionFiles.read(file("qgc-plan-export-fivemile.kml"));
        assertThat(mission.home()).contains(new GeoPoint(37.9489151, -91.7845128, 0));
        FlightPlan plan = plan(mission, OptionalDouble.empty());
        // 40 ft = 12.19 m above sea level, home at 0 m: 12.19 m above home, not 5 m.
        assertThat(plan.waypoints()).extracting(w -> w.point().z()).containsOnly(12.19);
    }

    @Test
    void loiterTurnsIsItsCircleAroundTheCentre() throws Exception {
        Mission mission = MissionFiles.read(file("ardupilot-copter_loiterturns_mission.txt"));
        UtmProjection projection = projection(mission);
        FlightPlan plan = plan(mission, OptionalDouble.empty());
        // Item 4 (seq 4): one turn of radius 10 m around its position, at 30 m.
        UtmPoint centre = projection.toUtm(new GeoPoint(-35.36255880, 149.16393850, 0));
        List<UtmPoint> circle = plan.waypoints().stream().filter(w -> w.seq() == 4)
                .map(PlanWaypoint::point).toList();
        assertThat(circle).hasSize(9).allSatisfy(p -> {
            assertThat(p.distance2d(centre.withZ(p.z()))).isCloseTo(10, within(1e-6));
            assertThat(p.z()).isEqualTo(30);
        });
        assertThat(circle.get(8).distance2d(circle.get(0))).isLessThan(1e-6);
        // Item 2 circles the copter's own position (lat/lon 0) at 5 m: centred on home.
        UtmPoint home = projection.toUtm(mission.home().orElseThrow());
        plan.waypoints().stream().filter(w -> w.seq() == 2).forEach(w ->
                assertThat(w.point().distance2d(home.withZ(w.point().z())))
                        .isCloseTo(5, within(1e-6)));
        // After the circle the UAV heads for the next item's points.
        int afterSecond = plan.nextIndex(2);
        assertThat(plan.waypoints().get(afterSecond).seq()).isEqualTo(3);
    }

    @Test
    void zeroPositionMeansWhereTheCopterIsAndZeroAltitudeTheAltitudeItIsAt() throws Exception {
        Mission mission = MissionFiles.read(file("own-loiters.waypoints"));
        FlightPlan plan = plan(mission, OptionalDouble.empty());
        // Item 8 flies home at altitude 0: the 25 m of the circle before it.
        PlanWaypoint home = plan.waypoints().stream().filter(w -> w.seq() == 8).findFirst()
                .orElseThrow();
        assertThat(home.point().z()).isEqualTo(25);
        // NAV_DELAY (6) has no point; reaching it leaves the UAV heading for item 8.
        assertThat(plan.waypoints().get(plan.nextIndex(6)).seq()).isEqualTo(8);
        // The DO item after it is skipped too.
        assertThat(plan.waypoints().get(plan.nextIndex(7)).seq()).isEqualTo(8);
    }

    private static FlightPlan plan(Mission mission, OptionalDouble guided) {
        GeoPoint home = mission.home().orElse(mission.items().get(0).position());
        return FlightPlans.from(mission, projection(mission), home.altitude(), RTL_ALTITUDE,
                guided);
    }

    private static UtmProjection projection(Mission mission) {
        return UtmProjection.forHome(mission.home().orElse(mission.items().get(0).position()));
    }

    private static Path file(String name) throws Exception {
        return QgcWplReaderTest.resource("real/" + name);
    }
}
