package org.mbcap.sim.copter;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.mbcap.geo.PlanarGeometry;
import org.mbcap.geo.UtmPoint;
import org.mbcap.protocol.CornerModel;

/**
 * The corner the copter cuts at a fast waypoint against the reference's dc(v, α) (§1.5) and
 * the turn start against dwp(v) (§1.6).
 */
class CornerCutTest {

    private static final double LEG = 600;

    /** What one flight through a corner measured. */
    private record Corner(double deviation, double turnStart, double reachedBefore,
            double slowest) {
    }

    @ParameterizedTest(name = "{0} m/s, {1} deg")
    @CsvSource({"5, 30", "5, 60", "5, 90", "10, 30", "10, 60", "10, 90", "15, 30", "15, 60",
        "15, 90", "7.5, 45", "12.5, 75"})
    void cutsTheCornerByTheReferencesDcWithinThirtyPercent(double speed, double turnDeg) {
        Corner c = fly(speed, turnDeg, 0.05);
        double dc = CornerModel.cornerDeviation(speed, Math.toRadians(turnDeg));
        assertThat(c.deviation()).isBetween(0.7 * dc, 1.3 * dc);
    }

    @ParameterizedTest(name = "{0} m/s, {1} deg")
    @CsvSource({"10, 30", "10, 60", "10, 90", "15, 30", "15, 60", "15, 90"})
    void startsTurningNearTheWaypointThresholdAtTenAndFifteenMetresPerSecond(double speed,
            double turnDeg) {
        Corner c = fly(speed, turnDeg, 0.05);
        double dwp = CornerModel.waypointThreshold(speed);
        assertThat(c.turnStart()).isBetween(0.75 * dwp, 1.4 * dwp);
    }

    @ParameterizedTest(name = "{0} deg")
    @CsvSource({"30", "60", "90"})
    void atFiveMetresPerSecondTurnsEarlierBecauseTheReferencesDcIsLargeThere(double turnDeg) {
        // dc(5, 90°) = 10.7 m is more than dc(7.5, 90°) = 8.3 m: no turn starting at
        // dwp(5) = 10.8 m could cut that much, so the turn starts 1.5 to 3 dwp early.
        Corner c = fly(5, turnDeg, 0.05);
        double dwp = CornerModel.waypointThreshold(5);
        assertThat(c.turnStart()).isBetween(1.2 * dwp, 3.0 * dwp);
    }

    @ParameterizedTest(name = "{0} m/s, {1} deg")
    @CsvSource({"5, 90", "10, 60", "15, 30"})
    void fastWaypointIsReportedReachedWhenTheTurnStartsWithoutStopping(double speed,
            double turnDeg) {
        Corner c = fly(speed, turnDeg, 0.05);
        assertThat(c.reachedBefore()).isGreaterThan(c.turnStart() * 0.9)
                .isLessThan(c.turnStart() * 1.3);
        // Both legs' speeds add up through the turn: the slowest point is v·cos(α/2).
        double expected = speed * Math.cos(Math.toRadians(turnDeg) / 2);
        assertThat(c.slowest()).isBetween(0.95 * expected, 1.02 * expected);
    }

    @ParameterizedTest(name = "dt {0} s")
    @CsvSource({"0.01", "0.02", "0.1"})
    void cornerCutDoesNotDependOnTheStepSize(double dt) {
        double reference = fly(10, 60, 0.05).deviation();
        assertThat(fly(10, 60, dt).deviation()).isBetween(reference - 0.2, reference + 0.2);
    }

    /** Flies take-off, (LEG, 0), then a turn of {@code turnDeg} to the left, at 20 m. */
    private static Corner fly(double speed, double turnDeg, double dt) {
        UtmPoint corner = Flight.at(LEG, 0);
        double th = Math.toRadians(turnDeg);
        UtmPoint next = Flight.at(LEG + LEG * Math.cos(th), LEG * Math.sin(th));
        CopterMission m = CopterMission.simple(Flight.HOME, Flight.ALTITUDE,
                List.of(corner, next), true);
        Flight f = new Flight(Flight.copter(CopterConfig.ARDUCOPTER_DEFAULTS.withWpSpeed(speed),
                m, Wind.CALM), dt);
        f.takeOff();
        double deviation = Double.MAX_VALUE;
        double turnStart = Double.NaN;
        double reachedBefore = Double.NaN;
        double slowest = Double.MAX_VALUE;
        UtmPoint prev = f.copter.truePosition();
        while (f.copter.lastReachedSeq() < 3) {
            f.step();
            UtmPoint p = f.copter.truePosition();
            deviation = Math.min(deviation, PlanarGeometry.distanceToSegment(corner, prev, p));
            if (Double.isNaN(turnStart) && Math.abs(p.y()) > 0.05) {
                turnStart = LEG - PlanarGeometry.lineParameter(p, Flight.HOME, corner) * LEG;
            }
            if (Double.isNaN(reachedBefore) && f.copter.lastReachedSeq() == 2) {
                reachedBefore = p.distance2d(corner);
            }
            if (f.copter.lastReachedSeq() == 2 && p.distance2d(corner) < reachedBefore) {
                slowest = Math.min(slowest, f.copter.trueGroundSpeed());
            }
            prev = p;
            if (f.seconds() > 600) {
                throw new AssertionError("never reached the corner's next waypoint");
            }
        }
        return new Corner(deviation, turnStart, reachedBefore, slowest);
    }
}
