package org.mbcap.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** Reference §1.5-1.6: the corner-cut fit dc(v, α) and the waypoint threshold dwp(v). */
class CornerModelTest {

    @ParameterizedTest(name = "dc({0} m/s, {1} rad) = {2}")
    @CsvSource({
        "5,   0.7853981633974483, 4.514",   // (5, pi/4)
        "10,  1.5707963267948966, 15.040",  // (10, pi/2)
        "10,  0.7853981633974483, 11.106",  // (10, pi/4)
        "2.5, 0.2,                0.295",
        "15,  1.0,                29.542",
        "10,  -0.7853981633974483, 11.106", // a right turn cuts as deep
    })
    void cornerDeviationMatchesTheReferenceVectors(double v, double alpha, double dc) {
        assertThat(CornerModel.cornerDeviation(v, alpha)).isCloseTo(dc, within(0.0005));
    }

    @ParameterizedTest(name = "dwp({0} m/s) = {1}")
    @CsvSource({"2.5, 2.607", "5, 10.779", "10, 45.671", "15, 105.3"})
    void waypointThresholdMatchesTheReference(double v, double dwp) {
        assertThat(CornerModel.waypointThreshold(v)).isCloseTo(dwp, within(0.05));
    }
}
