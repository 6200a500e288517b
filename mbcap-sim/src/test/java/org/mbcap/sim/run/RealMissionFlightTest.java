package org.mbcap.sim.run;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.mission.MissionItem;
import org.mbcap.sim.export.TrackPoint;
import org.mbcap.sim.fleet.FleetBuilder;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioException;
import org.mbcap.sim.scenario.ScenarioLoader;
import org.mbcap.sim.scenario.UavSpec;

/**
 * Flies the real mission files of mbcap-core's {@code missions/real/} (their README says what
 * each is and where it came from) in fast time, one UAV each, and checks the copter flies each
 * item as ArduCopter does (ArduCopter/mode_auto.cpp).
 */
class RealMissionFlightTest {

    private static final Path REAL = Path.of("../mbcap-core/src/test/resources/missions/real")
            .toAbsolutePath().normalize();

    /** The scenario fields of an ArduCopter 4.x copter. */
    private static final String ARDUCOPTER_4 = ", \"vehicle\": \"arducopter-4\"";
    /** An ArduCopter 4.x copter allowed 60 deg of lean, which can fly 15 m/s. */
    private static final String FAST_COPTER = ARDUCOPTER_4
            + ", \"copter\": {\"ANGLE_MAX\": 6000}";

    @TempDir
    Path dir;

    @ParameterizedTest(name = "{0}")
    @ValueSource(strings = {"qgc-SectionTest.plan", "qgc-survey.plan",
        "px4-MC_mission_box.plan", "qgc-plan-export-fivemile.kml", "qgc-polyline.kml",
        "ardupilot-DO_CHANGE_SPEED-mission.txt", "ardupilot-copter_loiterturns_mission.txt",
        "ardupilot-copter_AVC2013_mission.txt", "ardupilot-copter_nav_delay.txt",
        "ardupilot-CMAC-copter-navtest.txt", "missionplanner-speed-loiter.waypoints",
        "own-corridor-scan.plan", "own-loiters.waypoints", "own-path.kmz"})
    void everyAcceptedFileIsFlownItemByItemToTheGround(String name) throws Exception {
        SimulationResult r = fly(scenario(name, ""));
        assertThat(r.allFinished()).as(name + " finished").isTrue();
        SimUav u = r.uavs().get(0);
        List<Integer> moves = new ArrayList<>();
        List<MissionItem> items = r.scenario().uavs().get(0).mission().items();
        for (int i = 0; i < items.size(); i++) {
            if (items.get(i).command().isNavigation()) {
                moves.add(i + 1);
            }
        }
        // Every navigation item reached, in order, and nothing else (DO items are skipped).
        assertThat(u.copter().reachedSeqs()).containsExactlyElementsOf(moves);
        assertThat(u.copter().landed()).isTrue();
    }

    @Test
    void doChangeSpeedSetsTheSpeedOfTheLegsThatFollow() throws Exception {
        // A copter that can fly 15 m/s: the measured SITL airframes (issue 18) cannot, the 3.5
        // quad's drag holds 15 m/s only at its full 45 deg lean and 4.x's 10 m/s at its
        // default 30 deg; 4.x at 60 deg flies each leg at its DO_CHANGE_SPEED.
        SimulationResult r = fly(scenario("ardupilot-DO_CHANGE_SPEED-mission.txt", "", 7200,
                FAST_COPTER));
        UavSpec spec = r.scenario().uavs().get(0);
        assertThat(spec.notes()).anyMatch(n -> n.contains("mission item 8 (DO_CHANGE_SPEED"
                + " 16 m/s) is flown at 15 m/s"));
        List<TrackPoint> track = r.uavs().get(0).track();
        UtmProjection p = FleetBuilder.projection(r.scenario());
        List<UtmPoint> wps = List.of(at(p, -35.3632620, 149.1652370),
                at(p, -35.36265600, 149.16507200), at(p, -35.36017400, 149.16790800),
                at(p, -35.36329600, 149.16924400), at(p, -35.36411500, 149.16574700));
        double[] speeds = {4, 15, 10, 15};
        int from = 0;
        for (int leg = 0; leg < speeds.length; leg++) {
            int to = closest(track, wps.get(leg + 1), from);
            double max = maxSpeed(track, from, to);
            assertThat(max).as("leg %d", leg + 1).isCloseTo(speeds[leg],
                    within(0.03 * speeds[leg] + 0.1));
            from = to;
        }
        // RTL flies WPNAV_SPEED, not the mission's override (ModeRTL re-initialises the speed).
        assertThat(maxSpeed(track, from, track.size() - 1)).isCloseTo(5, within(0.2));
    }

    @Test
    void loitersHoldTheirTimeAndCircleTheirTurns() throws Exception {
        // ArduCopter 4.x: the loiter time runs from the S-curve's end, once the copter is at
        // rest there (3.5 starts it on entering WPNAV_RADIUS, still moving; issue 18).
        SimulationResult r = fly(scenario("own-loiters.waypoints", "", 7200, ARDUCOPTER_4));
        List<TrackPoint> track = r.uavs().get(0).track();
        UtmProjection p = FleetBuilder.projection(r.scenario());
        // LOITER_TIME 10 s at about 150 m east and 150 m north of home, at 25 m.
        UtmPoint b = at(p, 39.48395135, -0.34454913).withZ(25);
        // At least its 10 s; a little more, as the hold starts after the copter has come to
        // rest and it takes a moment to leave the point.
        assertThat(timeStillNear(track, b, 1.0)).isGreaterThanOrEqualTo(10.0)
                .isLessThan(13.0);
        // The leg to it was flown at DO_CHANGE_SPEED's 8 m/s.
        assertThat(maxSpeed(track, 0, closest(track, b, 0))).isCloseTo(8, within(0.3));
        // LOITER_TURNS: 2 counter-clockwise turns of 20 m around a point 150 m north of home.
        UtmPoint centre = at(p, 39.48395135, -0.34630000).withZ(25);
        double swept = sweptOnCircle(track, centre, 20, 1.0);
        assertThat(swept / (2 * Math.PI)).isCloseTo(2.0, within(0.1));
        // Item 8 flies home at altitude 0: the altitude it is at, 25 m; RTL keeps it (> RTL_ALT).
        assertThat(track.stream().mapToDouble(t -> t.position().z()).max().orElseThrow())
                .isCloseTo(25, within(0.5));
    }

    @Test
    void missionWithoutTakeoffIsRefusedUnlessTheScenarioAsksForAGuidedTakeoff()
            throws Exception {
        ScenarioException e = catchThrowableOfType(ScenarioException.class,
                () -> scenario("missionplanner-no-takeoff.waypoints", ""));
        assertThat(e.getMessage()).contains("missionplanner-no-takeoff.waypoints:3: the first"
                + " item after home must be a take-off (command 22)", "Missing Takeoff Cmd");
        SimulationResult r = fly(scenario("missionplanner-no-takeoff.waypoints",
                ", \"guidedTakeoff\": 10"));
        assertThat(r.allFinished()).isTrue();
        List<TrackPoint> track = r.uavs().get(0).track();
        UtmPoint home = track.get(0).position();
        // It climbs at home in GUIDED, then flies the waypoints at 100 m in AUTO.
        TrackPoint climbed = track.stream().filter(t -> t.position().z() >= 9).findFirst()
                .orElseThrow();
        assertThat(climbed.position().distance2d(home)).isLessThan(0.5);
        assertThat(track.stream().mapToDouble(t -> t.position().z()).max().orElseThrow())
                .isCloseTo(100, within(0.5));
        assertThat(r.uavs().get(0).copter().reachedSeqs()).containsExactly(1, 2, 3, 4, 5, 6);
    }

    @Test
    void endSaysWhatAMissionEndingInTheAirDoes() throws Exception {
        SimulationResult land = fly(scenario("qgc-SectionTest.plan", "", 7200, ARDUCOPTER_4));
        SimulationResult land35 = fly(scenario("qgc-SectionTest.plan", ""));
        SimulationResult rtl = fly(scenario("qgc-SectionTest.plan", ", \"end\": \"rtl\""));
        SimulationResult hold = fly(scenario("qgc-SectionTest.plan", ", \"end\": \"hold\"",
                600));
        UtmProjection p = FleetBuilder.projection(land.scenario());
        UtmPoint last = at(p, 47.63261386, -122.08661094);
        UtmPoint home = at(p, 47.633389756176875, -122.09076300000001);
        assertThat(land.allFinished()).isTrue();
        assertThat(end(land).distance2d(last)).isLessThan(2);
        // ArduCopter 3.5 (the default) flies its last waypoint fast: reached a leash before
        // the copter gets there, it lands where it stops, short of the waypoint (issue 18).
        UtmPoint before = at(p, 47.63345253, -122.08725467);
        assertThat(land35.allFinished()).isTrue();
        assertThat(end(land35).distance2d(last)).isLessThan(10);
        assertThat(end(land35).distance2d(before)).isLessThan(before.distance2d(last));
        assertThat(land.scenario().uavs().get(0).notes()).anyMatch(n -> n.contains(
                "the mission ends in the air; the UAV lands at its last waypoint"));
        assertThat(rtl.allFinished()).isTrue();
        assertThat(end(rtl).distance2d(home)).isLessThan(2);
        // "hold" holds in AUTO at the last waypoint, as ArduCopter does, until the time limit.
        assertThat(hold.allFinished()).isFalse();
        assertThat(hold.uavs().get(0).copter().mode()).isEqualTo(FlightMode.AUTO);
        assertThat(end(hold).distance2d(last)).isLessThan(2);
        assertThat(end(hold).z()).isCloseTo(20, within(0.5));
        // A file that ends on the ground keeps its end.
        ScenarioException e = catchThrowableOfType(ScenarioException.class, () ->
                scenario("px4-MC_mission_box.plan", ", \"end\": \"rtl\""));
        assertThat(e.getMessage()).contains("the mission file ends with 21 (LAND)");
    }

    @Test
    void originIsTheFirstMissionsHomeSoAFileFromAnywhereFliesAsItIs() throws Exception {
        Scenario s = scenario("px4-MC_mission_box.plan", "");
        assertThat(s.origin()).isEqualTo(new GeoPoint(47.397742, 8.545594, 488));
        assertThat(FleetBuilder.projection(s).toString()).contains("32");
        UavSpec u = s.uavs().get(0);
        assertThat(u.notes()).anyMatch(n -> n.contains("no \"origin\" given; the run's origin"
                + " is this mission's home"));
        assertThat(u.speed()).isEqualTo(5.0);  // the plan's hoverSpeed
        SimulationResult r = fly(s);
        List<TrackPoint> track = r.uavs().get(0).track();
        // Altitudes are above home: the box at 10 m, not 488 m + 10 m.
        assertThat(track.stream().mapToDouble(t -> t.position().z()).max().orElseThrow())
                .isCloseTo(10, within(0.3));
    }

    @Test
    void qgroundcontrolKmlExportIsFlownAtItsAbsoluteAltitude() throws Exception {
        SimulationResult r = fly(scenario("qgc-plan-export-fivemile.kml", ""));
        List<TrackPoint> track = r.uavs().get(0).track();
        // 12.19 m above sea level with home at 0 m: 12.19 m up, not the 5 m of a KML default.
        assertThat(track.stream().mapToDouble(t -> t.position().z()).max().orElseThrow())
                .isCloseTo(12.19, within(0.3));
    }

    @Test
    void aMissionThatStatesNoSpeedFliesAtTheDefaultSaidInOneLine() throws Exception {
        UavSpec u = scenario("ardupilot-CMAC-copter-navtest.txt", "").uavs().get(0);
        assertThat(u.speed()).isEqualTo(ScenarioLoader.DEFAULT_SPEED);
        assertThat(u.notes()).filteredOn(n -> n.contains("states no speed")).singleElement()
                .asString().contains("it flies at 5 m/s, ArduCopter's WPNAV_SPEED default");
    }

    private Scenario scenario(String file, String uavFields) throws Exception {
        return scenario(file, uavFields, 7200);
    }

    private Scenario scenario(String file, String uavFields, double timeLimit)
            throws Exception {
        return scenario(file, uavFields, timeLimit, "");
    }

    private Scenario scenario(String file, String uavFields, double timeLimit,
            String scenarioFields) throws Exception {
        Path s = dir.resolve("real.json");
        Files.writeString(s, """
                {"name": "real", "protocol": "none", "timeLimit": %s%s,
                 "uavs": [{"id": 1, "mission": "%s"%s}]}
                """.formatted(timeLimit, scenarioFields, REAL.resolve(file), uavFields));
        return ScenarioLoader.load(s);
    }

    private static SimulationResult fly(Scenario s) {
        return new Simulation(s, RunOptions.quiet()).run();
    }

    private static UtmPoint at(UtmProjection p, double lat, double lon) {
        return p.toUtm(new GeoPoint(lat, lon, 0));
    }

    private static UtmPoint end(SimulationResult r) {
        List<TrackPoint> t = r.uavs().get(0).track();
        return t.get(t.size() - 1).position();
    }

    /** The index of the track point nearest {@code p} (horizontally) from {@code from} on. */
    private static int closest(List<TrackPoint> track, UtmPoint p, int from) {
        int best = from;
        for (int i = from; i < track.size(); i++) {
            if (track.get(i).position().distance2d(p)
                    < track.get(best).position().distance2d(p)) {
                best = i;
            }
        }
        return best;
    }

    private static double maxSpeed(List<TrackPoint> track, int from, int to) {
        double max = 0;
        for (int i = from; i <= to; i++) {
            max = Math.max(max, track.get(i).speed());
        }
        return max;
    }

    /** The longest time the copter stays within {@code radius} of {@code p}, almost still. */
    private static double timeStillNear(List<TrackPoint> track, UtmPoint p, double radius) {
        double best = 0;
        double since = Double.NaN;
        for (TrackPoint t : track) {
            boolean near = t.position().distance3d(p) <= radius && t.speed() < 0.3;
            if (near && Double.isNaN(since)) {
                since = t.t();
            } else if (!near && !Double.isNaN(since)) {
                best = Math.max(best, t.t() - since);
                since = Double.NaN;
            }
        }
        return best;
    }

    /**
     * The angle [rad] swept counter-clockwise around {@code centre} while the copter stays
     * within {@code tolerance} of the circle of {@code radius} (the longest such stretch).
     */
    private static double sweptOnCircle(List<TrackPoint> track, UtmPoint centre, double radius,
            double tolerance) {
        double best = 0;
        double swept = 0;
        double last = Double.NaN;
        for (TrackPoint t : track) {
            double dx = t.position().x() - centre.x();
            double dy = t.position().y() - centre.y();
            boolean on = Math.abs(Math.hypot(dx, dy) - radius) <= tolerance;
            double a = Math.atan2(dy, dx);
            if (on && !Double.isNaN(last)) {
                double d = a - last;
                d = Math.atan2(Math.sin(d), Math.cos(d));
                swept += d;
                best = Math.max(best, swept);
            } else if (!on) {
                swept = 0;
            }
            last = on ? a : Double.NaN;
        }
        return best;
    }
}
