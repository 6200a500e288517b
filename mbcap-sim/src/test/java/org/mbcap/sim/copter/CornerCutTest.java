package org.mbcap.sim.copter;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.mbcap.geo.UtmPoint;

/**
 * How each generation turns at a waypoint it flies through, from its own navigation (never
 * from the protocol's corner model): 3.5's leash-based target reaches the waypoint a leash
 * before the copter does and the copter cuts the corner by metres to tens of metres; 4.x's
 * S-curves overlap only within WPNAV_RADIUS. The measured figures are in copter-test.
 */
class CornerCutTest {

    private static final VehicleProfile OLD = VehicleProfile.ARDUCOPTER_3_5;
    private static final VehicleProfile NEW = VehicleProfile.ARDUCOPTER_4;

    @ParameterizedTest(name = "{0} m/s")
    @CsvSource({"5", "10", "15"})
    void theOldAutopilotReportsAFastWaypointReachedAboutALeashBeforeTheCopterGetsThere(
            double speed) {
        double leg = Manoeuvres.cornerLeg(speed);
        CopterMission m = CopterMission.simple(Flight.HOME, 30, List.of(
                new UtmPoint(2 * leg, 0, 30), new UtmPoint(2 * leg, leg, 30)), false);
        Flight f = new Flight(Flight.copter(OLD, OLD.defaults().withWpSpeed(speed), m,
                Wind.CALM), 0.05);
        f.takeOff();
        double[] at = {Double.NaN};
        f.copter.addMissionItemReachedListener(seq -> {
            if (seq == 2) {
                at[0] = 2 * leg - f.copter.truePosition().x();
            }
        });
        f.runUntil(() -> !Double.isNaN(at[0]), 400);
        // The leash at WPNAV_SPEED v and WPNAV_ACCEL 1 m/s²: 0.5 + v²/2 m (13, 50.5, 113 m);
        // ArduCopter 3.5.7 reported it 12.7, 49.7 and 107 m before (docs/copter-test).
        double leash = 0.5 + speed * speed / 2;
        double flown = Math.min(speed, f.copter.trueGroundSpeed());
        assertThat(at[0]).isCloseTo(leash * flown / speed, within(0.15 * leash));
    }

    @Test
    void theOldAutopilotCutsMoreTheFasterItFliesAndAlmostStopsAtASharpTurn() {
        List<Manoeuvres.Corner> slow = Manoeuvres.corners(OLD, OLD.defaults(), 5, 0.05);
        List<Manoeuvres.Corner> fast = Manoeuvres.corners(OLD, OLD.defaults(), 10, 0.05);
        assertThat(fast.get(1).closest()).isGreaterThan(2 * slow.get(1).closest());
        assertThat(fast.get(0).turnStart()).isGreaterThan(20);
        // 135 deg: the target waits at the waypoint while the copter still moves away from
        // the new track, so the copter comes to it and nearly stops.
        assertThat(fast.get(2).closest()).isLessThan(0.5);
        assertThat(fast.get(2).minSpeed()).isLessThan(0.5);
    }

    @ParameterizedTest(name = "{0} m/s")
    @CsvSource({"5", "10", "15"})
    void theNewAutopilotPassesEveryCornerWithinTheWaypointRadiusSlowerTheSharperItIs(
            double speed) {
        List<Manoeuvres.Corner> c = Manoeuvres.corners(NEW, NEW.defaults(), speed, 0.05);
        for (Manoeuvres.Corner k : c) {
            assertThat(k.closest()).isLessThan(NEW.defaults().wpRadius());
            assertThat(k.turnStart()).isLessThan(8);
        }
        assertThat(c.get(0).minSpeed()).isGreaterThan(c.get(1).minSpeed());
        assertThat(c.get(1).minSpeed()).isGreaterThan(c.get(2).minSpeed());
    }

    @Test
    void theNewAutopilotReportsAFastWaypointReachedAtTheTurnsMidPoint() {
        CopterMission m = CopterMission.simple(Flight.HOME, 30, List.of(
                new UtmPoint(500, 0, 30), new UtmPoint(500, 300, 30)), false);
        Flight f = new Flight(Flight.copter(NEW, NEW.defaults(), m, Wind.CALM), 0.05);
        f.takeOff();
        double[] at = {Double.NaN};
        f.copter.addMissionItemReachedListener(seq -> {
            if (seq == 2) {
                at[0] = f.copter.truePosition().distance2d(new UtmPoint(500, 0, 30));
            }
        });
        f.runUntil(() -> !Double.isNaN(at[0]), 200);
        // ArduCopter 4.7 reported the 90 deg corner 1.3 m from the waypoint (docs/copter-test).
        assertThat(at[0]).isLessThan(3);
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource({"arducopter-3.5", "arducopter-4"})
    void theCornerDoesNotDependOnTheStepSize(String name) {
        VehicleProfile p = VehicleProfile.byName(name).orElseThrow();
        List<Manoeuvres.Corner> coarse = Manoeuvres.corners(p, p.defaults(), 10, 0.05);
        List<Manoeuvres.Corner> fine = Manoeuvres.corners(p, p.defaults(), 10, 0.01);
        for (int k = 0; k < 3; k++) {
            assertThat(coarse.get(k).closest()).isCloseTo(fine.get(k).closest(),
                    within(0.15 + 0.05 * fine.get(k).closest()));
        }
    }
}
