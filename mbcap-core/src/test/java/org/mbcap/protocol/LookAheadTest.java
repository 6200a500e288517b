package org.mbcap.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.mbcap.beacon.BeaconCodec;

/** Paper Eq. 2 and §4.4: look-ahead distance, point count and beacon size. */
class LookAheadTest {

    private static int beaconBytes(MbcapParams p, double v) {
        return new BeaconCodec(p.pointEncoding()).size(p.predictedPointsAfterFirst(v) + 1);
    }

    /** Expected values worked by hand from the LOITER fit and Eq. 2 (dreact 1 s, dcomm 2 s). */
    @ParameterizedTest(name = "MBCAP-e at {0} m/s: d = {1} m, N = {2}, {3} bytes")
    @CsvSource({
        "1,  7.84,  16, 448",
        "2,  13.6,  14, 400",
        "5,  30.88, 13, 376",
        "8,  42.23, 11, 328",
        "10, 51.83, 11, 328",
        "15, 75.83, 11, 328",
    })
    void mbcapEPredictsTheDistanceOfEquation2(double v, double d, int n, int bytes) {
        MbcapParams e = MbcapParams.MBCAP_E;
        assertThat(e.lookAheadDistance(v)).isCloseTo(d, within(1e-9));
        assertThat(e.predictedPointsAfterFirst(v)).isEqualTo(n);
        assertThat(beaconBytes(e, v)).isEqualTo(bytes);
    }

    @ParameterizedTest(name = "MBCAP-i at {0} m/s: 50 points, 640 bytes")
    @CsvSource({"1", "2", "5", "8", "10", "15"})
    void mbcapISendsFiftyFloatPointsAtEverySpeed(double v) {
        MbcapParams i = MbcapParams.MBCAP_I;
        assertThat(i.predictedPointsAfterFirst(v) + 1).isEqualTo(50);
        assertThat(beaconBytes(i, v)).isEqualTo(640);
        assertThat(i.lookAheadDistance(v)).isEqualTo(90.0);
    }

    /** The reference's own worked table (§1.4), which uses the later BRAKE-mode fit. */
    @ParameterizedTest(name = "BRAKE fit at {0} m/s: dbrake {1}, d {2}, N {3}")
    @CsvSource({
        "1,  1.6,   7.1,   15",
        "2,  3.3,   11.8,  12",
        "5,  8.4,   25.9,  11",
        "8,  12.7,  39.2,  10",
        "10, 16.44, 48.94, 10",
        "15, 25.79, 73.29, 10",
    })
    void equation2MatchesTheReferenceTableWithTheBrakeFit(double v, double brake, double d,
            int n) {
        MbcapParams p = MbcapParamsJson.fromJson(
                "{\"preset\":\"MBCAP-e\",\"brakeModel\":" + brakeFitJson() + "}");
        assertThat(p.brakeModel().stoppingDistance(v)).isCloseTo(brake, within(1e-9));
        assertThat(p.lookAheadDistance(v)).isCloseTo(d, within(1e-9));
        assertThat(p.predictedPointsAfterFirst(v)).isEqualTo(n);
    }

    @Property(tries = 500)
    void mbcapEBeaconsStayWithinThePapersRange(
            @ForAll @DoubleRange(min = 1, max = 15) double v) {
        MbcapParams e = MbcapParams.MBCAP_E;
        int points = e.predictedPointsAfterFirst(v) + 1;
        assertThat(points).isBetween(12, 17);
        assertThat(beaconBytes(e, v)).isBetween(328, 448);
        // "a maximum of 9 s in the future"
        assertThat((points - 1) * e.hopTime()).isLessThanOrEqualTo(9.0);
    }

    @ParameterizedTest(name = "{0} m/s is below the minimum speed")
    @CsvSource({"0", "0.5", "0.999"})
    void belowTheMinimumSpeedOnlyThePositionIsSent(double v) {
        assertThat(MbcapParams.MBCAP_E.lookAheadDistance(v)).isZero();
        assertThat(MbcapParams.MBCAP_E.predictedPointsAfterFirst(v)).isZero();
    }

    private static String brakeFitJson() {
        return MbcapParamsJson.toTree(MbcapParams.MBCAP_E).get("brakeModel").toString()
                .replace("2.76", "1.7").replace("-0.42", "-0.1")
                .replace("\"fromSpeed\":5.0,\"slope\":0.58,\"intercept\":10.48",
                        "\"fromSpeed\":6.0,\"slope\":1.3,\"intercept\":2.3")
                .replace("\"fromSpeed\":7.5,\"slope\":1.8,\"intercept\":1.33",
                        "\"fromSpeed\":8.0,\"slope\":1.87,\"intercept\":-2.26");
    }
}
