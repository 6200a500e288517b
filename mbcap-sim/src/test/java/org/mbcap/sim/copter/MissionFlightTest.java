package org.mbcap.sim.copter;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.UtmPoint;

class MissionFlightTest {

    private static final CopterConfig DEFAULTS = CopterConfig.ARDUCOPTER_DEFAULTS;

    @Test
    void startsOnTheGroundDisarmedAtHomeInStabilize() {
        VirtualCopter c = Flight.over(DEFAULTS, Wind.CALM, 0.05, Flight.at(100, 0)).copter;
        assertThat(c.mode()).isEqualTo(FlightMode.STABILIZE);
        assertThat(c.armed()).isFalse();
        assertThat(c.landed()).isTrue();
        assertThat(c.truePosition()).isEqualTo(Flight.HOME);
        assertThat(c.lastReachedSeq()).isZero();
    }

    @Test
    void takeOffClimbsVerticallyToTheFirstItemsAltitudeAtTwoAndAHalfMetresPerSecond() {
        Flight f = Flight.over(DEFAULTS, Wind.CALM, 0.05, Flight.at(100, 0));
        f.copter.arm();
        f.copter.startMission();
        double[] maxClimb = {0};
        double[] maxDrift = {0};
        f.run(6, c -> {
            maxClimb[0] = Math.max(maxClimb[0], c.trueVerticalSpeed());
            maxDrift[0] = Math.max(maxDrift[0], c.truePosition().distance2d(Flight.HOME));
        });
        assertThat(f.copter.mode()).isEqualTo(FlightMode.AUTO);
        assertThat(f.copter.landed()).isFalse();
        assertThat(maxClimb[0]).isCloseTo(2.5, within(0.05));
        assertThat(maxDrift[0]).isLessThan(0.01);
        f.runUntil(() -> f.copter.lastReachedSeq() == 1, 30);
        assertThat(f.copter.truePosition().z()).isCloseTo(Flight.ALTITUDE, within(2.0));
        // 2.45 s of spool-up, 20 m at 2.5 m/s is 8 s, plus the jerk-limited start and stop.
        assertThat(f.seconds()).isBetween(11.0, 16.0);
    }

    @Test
    void straightLegReachesPlannedSpeedAndReportsEachItemReachedInOrder() {
        Flight f = Flight.over(DEFAULTS.withWpSpeed(8), Wind.CALM, 0.05, Flight.at(400, 0),
                Flight.at(400, 400));
        List<Integer> events = new ArrayList<>();
        f.copter.addMissionItemReachedListener(events::add);
        f.takeOff();
        double[] top = {0};
        f.runUntil(() -> {
            top[0] = Math.max(top[0], f.copter.trueGroundSpeed());
            return f.copter.lastReachedSeq() == 2;
        }, 120);
        assertThat(top[0]).isCloseTo(8.0, within(0.1));
        f.runUntil(f.copter::finished, 300);
        assertThat(events).containsExactly(1, 2, 3, 4);
        assertThat(f.copter.reachedSeqs()).containsExactly(1, 2, 3, 4);
        assertThat(f.copter.currentSeq()).isEqualTo(4);
    }

    @Test
    void lastWaypointIsReachedStoppedWithinTheWaypointRadius() {
        Flight f = Flight.over(DEFAULTS, Wind.CALM, 0.05, Flight.at(300, 0));
        f.takeOff();
        f.runUntil(() -> f.copter.lastReachedSeq() == 2, 120);
        assertThat(f.copter.truePosition().distance2d(Flight.at(300, 0)))
                .isLessThanOrEqualTo(DEFAULTS.wpRadius());
        assertThat(f.copter.trueGroundSpeed()).isLessThan(0.5);
    }

    @Test
    void missionEndsLandedAndDisarmedAtItsLandPoint() {
        Flight f = Flight.over(DEFAULTS, Wind.CALM, 0.05, Flight.at(200, 100));
        f.takeOff();
        double[] fastest = {0};
        f.runUntil(() -> {
            if (f.copter.lastReachedSeq() == 2) {
                fastest[0] = Math.max(fastest[0], -f.copter.trueVerticalSpeed());
            }
            return f.copter.finished();
        }, 300);
        assertThat(f.copter.landed()).isTrue();
        assertThat(f.copter.armed()).isFalse();
        assertThat(f.copter.truePosition().z()).isEqualTo(0.0);
        assertThat(f.copter.truePosition().distance2d(Flight.at(200, 100))).isLessThan(1.0);
        assertThat(fastest[0]).isCloseTo(1.5, within(0.05));
    }

    @Test
    void landingSlowsToLandSpeedForTheLastTenMetres() {
        Flight f = Flight.over(DEFAULTS, Wind.CALM, 0.05, Flight.at(50, 0));
        f.takeOff();
        f.runUntil(() -> f.copter.truePosition().z() < 5 && f.copter.lastReachedSeq() == 2,
                200);
        assertThat(f.copter.trueVerticalSpeed()).isCloseTo(-0.5, within(0.01));
    }

    @Test
    void missionWithoutLandHoldsInAutoAtItsLastWaypoint() {
        CopterMission m = CopterMission.simple(Flight.HOME, 20, List.of(Flight.at(150, 0)),
                false);
        Flight f = new Flight(Flight.copter(DEFAULTS, m, Wind.CALM), 0.05);
        f.takeOff();
        f.runUntil(f.copter::missionComplete, 120);
        f.run(60);
        assertThat(f.copter.mode()).isEqualTo(FlightMode.AUTO);
        assertThat(f.copter.armed()).isTrue();
        assertThat(f.copter.finished()).isFalse();
        assertThat(f.copter.truePosition().distance3d(Flight.at(150, 0))).isLessThan(0.1);
    }

    @Test
    void missionWithoutLandLandsWhenTheConfigSaysSo() {
        CopterMission m = CopterMission.simple(Flight.HOME, 20, List.of(Flight.at(150, 0)),
                false);
        Flight f = new Flight(Flight.copter(DEFAULTS.withMissionEnd(MissionEnd.LAND), m,
                Wind.CALM), 0.05);
        f.takeOff();
        f.runUntil(f.copter::finished, 200);
        assertThat(f.copter.mode()).isEqualTo(FlightMode.LAND);
        assertThat(f.copter.reachedSeqs()).containsExactly(1, 2);
    }

    @Test
    void waypointWithHoldTimeStopsThereForThatLong() {
        List<Leg> legs = List.of(Leg.takeoff(1, 20), Leg.waypoint(2, Flight.at(100, 0), 5),
                Leg.waypoint(3, Flight.at(100, 100)), Leg.land(4));
        Flight f = new Flight(Flight.copter(DEFAULTS, new CopterMission(Flight.HOME, legs),
                Wind.CALM), 0.05);
        f.takeOff();
        f.runUntil(() -> f.copter.truePosition().distance2d(Flight.at(100, 0)) < 2
                && f.copter.trueGroundSpeed() < 0.01, 60);
        double stopped = f.seconds();
        f.runUntil(() -> f.copter.lastReachedSeq() == 2, 20);
        // The hold runs from the S-curve's end, a little after the copter has come to rest.
        assertThat(f.seconds() - stopped).isBetween(4.5, 6.5);
        assertThat(f.copter.truePosition().distance2d(Flight.at(100, 0))).isLessThan(0.2);
    }

    @Test
    void landItemWithCoordinatesFliesThereLevelThenLands() {
        UtmPoint landing = new UtmPoint(80, -60, 0);
        List<Leg> legs = List.of(Leg.takeoff(1, 15), Leg.waypoint(2, new UtmPoint(80, 0, 15)),
                Leg.landAt(3, landing));
        Flight f = new Flight(Flight.copter(DEFAULTS, new CopterMission(Flight.HOME, legs),
                Wind.CALM), 0.05);
        f.takeOff();
        f.runUntil(f.copter::finished, 200);
        assertThat(f.copter.truePosition().distance2d(landing)).isLessThan(1.0);
        assertThat(f.copter.reachedSeqs()).containsExactly(1, 2, 3);
    }

    @Test
    void returnToLaunchItemFliesHomeAndLands() {
        List<Leg> legs = List.of(Leg.takeoff(1, 10), Leg.waypoint(2, new UtmPoint(120, 0, 10)),
                Leg.returnToLaunch(3));
        Flight f = new Flight(Flight.copter(DEFAULTS, new CopterMission(Flight.HOME, legs),
                Wind.CALM), 0.05);
        f.takeOff();
        double[] highest = {0};
        f.runUntil(() -> {
            highest[0] = Math.max(highest[0], f.copter.truePosition().z());
            return f.copter.finished();
        }, 300);
        assertThat(f.copter.truePosition().distance2d(Flight.HOME)).isLessThan(1.0);
        assertThat(highest[0]).as("climbs to RTL_ALT 15 m first").isCloseTo(15, within(0.5));
        assertThat(f.copter.mode()).isEqualTo(FlightMode.AUTO);
        assertThat(f.copter.reachedSeqs()).containsExactly(1, 2, 3);
    }

    @Test
    void theOldAutopilotFliesItsLastWaypointFastAndLandsWhereItStops() {
        // ArduCopter 3.5 flies every waypoint without a hold time as fast: the last one is
        // reached when its target arrives, a leash before the copter; LAND then holds LOITER's
        // target, which LOITER's own leash (6.25 m) keeps close to the copter, so it comes
        // down tens of metres before the waypoint, never beyond it.
        VehicleProfile old = VehicleProfile.ARDUCOPTER_3_5;
        CopterMission m = CopterMission.simple(Flight.HOME, 20, List.of(Flight.at(600, 0)),
                true);
        Flight f = new Flight(Flight.copter(old, old.defaults().withWpSpeed(10), m, Wind.CALM),
                0.05);
        f.takeOff();
        double[] at = {Double.NaN};
        f.copter.addMissionItemReachedListener(seq -> {
            if (seq == 2) {
                at[0] = 600 - f.copter.truePosition().x();
            }
        });
        f.runUntil(f.copter::finished, 300);
        assertThat(at[0]).isBetween(30.0, 60.0);
        double shortBy = 600 - f.copter.truePosition().x();
        assertThat(shortBy).isBetween(0.0, at[0]);
        assertThat(f.copter.reachedSeqs()).containsExactly(1, 2, 3);
    }

    @Test
    void armedCopterLeftOnTheGroundDisarmsAfterDisarmDelay() {
        Flight f = Flight.over(DEFAULTS, Wind.CALM, 0.05, Flight.at(100, 0));
        f.copter.arm();
        f.run(9.5);
        assertThat(f.copter.armed()).isTrue();
        f.run(1.0);
        assertThat(f.copter.armed()).isFalse();
        assertThat(f.copter.hasFlown()).isFalse();
    }

    @Test
    void pathLengthIsTheHorizontalDistanceFlown() {
        Flight f = Flight.over(DEFAULTS, Wind.CALM, 0.05, Flight.at(300, 0));
        f.takeOff();
        f.runUntil(f.copter::finished, 200);
        // 300 m out, and the metre the stop overshoots and comes back.
        assertThat(f.copter.pathLength()).isCloseTo(300, within(1.5));
    }
}
