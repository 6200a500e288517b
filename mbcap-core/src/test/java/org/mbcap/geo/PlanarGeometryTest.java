package org.mbcap.geo;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class PlanarGeometryTest {

    private static UtmPoint p(double x, double y) {
        return new UtmPoint(x, y, 0);
    }

    @ParameterizedTest(name = "P({0},{1}) on A(0,0)-B(10,10) -> ({2},{3})")
    @CsvSource({
        "10, 0, 5, 5",
        "0, 10, 5, 5",
        "20, 20, 20, 20",   // beyond B: the line is infinite
        "-4, -2, -3, -3",
    })
    void footOfThePerpendicularFallsOnTheInfiniteLine(double px, double py, double fx,
            double fy) {
        UtmPoint foot = PlanarGeometry.footOnLine(p(px, py), p(0, 0), p(10, 10));
        assertThat(foot.x()).isCloseTo(fx, within(1e-12));
        assertThat(foot.y()).isCloseTo(fy, within(1e-12));
    }

    @Test
    void footInterpolatesAltitudeAlongTheLine() {
        UtmPoint foot = PlanarGeometry.footOnLine(p(5, 3), new UtmPoint(0, 0, 10),
                new UtmPoint(10, 0, 20));
        assertThat(foot.z()).isCloseTo(15.0, within(1e-12));
    }

    @Test
    void projectionOntoASegmentIsClampedToItsEnds() {
        assertThat(PlanarGeometry.projectOntoSegment(p(20, 5), p(0, 0), p(10, 0)))
                .isEqualTo(p(10, 0));
        assertThat(PlanarGeometry.projectOntoSegment(p(-3, 5), p(0, 0), p(10, 0)))
                .isEqualTo(p(0, 0));
        assertThat(PlanarGeometry.projectOntoSegment(p(4, 5), p(0, 0), p(10, 0)))
                .isEqualTo(p(4, 0));
    }

    @Test
    void distancesToSegmentAndLineDifferBeyondTheEnds() {
        assertThat(PlanarGeometry.distanceToSegment(p(13, 4), p(0, 0), p(10, 0)))
                .isCloseTo(5.0, within(1e-12));
        assertThat(PlanarGeometry.distanceToLine(p(13, 4), p(0, 0), p(10, 0)))
                .isCloseTo(4.0, within(1e-12));
        assertThat(PlanarGeometry.distanceToLine(p(3, 4), p(0, 0), p(0, 0)))
                .isCloseTo(5.0, within(1e-12));
    }

    @ParameterizedTest(name = "turn at B of A->B->C({0},{1}) = {2}")
    @CsvSource({
        "10, 10, 1.5707963267948966",    // left
        "10, -10, -1.5707963267948966",  // right
        "20, 0, 0",                      // straight
        "30, 10, 0.4636476090008061",    // gentle left
    })
    void signedTurnIsPositiveToTheLeft(double cx, double cy, double turn) {
        assertThat(PlanarGeometry.signedTurn(p(0, 0), p(10, 0), p(cx, cy)))
                .isCloseTo(turn, within(1e-12));
    }

    @Test
    void turnsWrapIntoMinusPiToPi() {
        double almostBack = PlanarGeometry.turnBetween(Math.toRadians(170),
                Math.toRadians(-170));
        assertThat(almostBack).isCloseTo(Math.toRadians(20), within(1e-12));
        assertThat(PlanarGeometry.turnBetween(Math.toRadians(-170), Math.toRadians(170)))
                .isCloseTo(Math.toRadians(-20), within(1e-12));
    }

    @Test
    void sideTellsLeftFromRight() {
        assertThat(PlanarGeometry.sideOf(p(5, 1), p(0, 0), p(10, 0))).isPositive();
        assertThat(PlanarGeometry.sideOf(p(5, -1), p(0, 0), p(10, 0))).isNegative();
    }

    @ParameterizedTest(name = "compass heading to ({0},{1}) = {2} deg")
    @CsvSource({"0, 1, 0", "1, 0, 90", "0, -1, 180", "-1, 0, 270"})
    void compassHeadingIsClockwiseFromNorth(double x, double y, double deg) {
        assertThat(Math.toDegrees(PlanarGeometry.compassHeading(p(0, 0), p(x, y))))
                .isCloseTo(deg, within(1e-9));
    }
}
