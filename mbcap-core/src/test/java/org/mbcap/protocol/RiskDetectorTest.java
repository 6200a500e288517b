package org.mbcap.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.protocol.Fixtures.SECOND;
import static org.mbcap.protocol.Fixtures.at;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.HeardBeacon;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.UtmPoint;

/**
 * The risk test of paper §4.4 and reference §5 as a truth table. The own UAV flies east along
 * y = 0 at 10 m/s from x = 0 (12 points, 0 .. 55 m); the other crosses x = 30 flying north.
 */
class RiskDetectorTest {

    private static final RiskDetector DETECTOR = new RiskDetector(MbcapParams.MBCAP_E);

    private static OwnPrediction own(double speed) {
        List<UtmPoint> pts = new ArrayList<>();
        for (int i = 0; i < 12; i++) {
            pts.add(at(5 * i, 0));
        }
        return new OwnPrediction(10 * SECOND, ProtocolState.NORMAL, speed, pts);
    }

    /**
     * The other's beacon: {@code points} points 5 m apart going north along x = {@code x},
     * starting at y = {@code y0}; its data captured {@code lagSeconds} before the own data.
     */
    private static HeardBeacon other(ProtocolState state, boolean landing, double speed,
            double x, double y0, int points, double lagSeconds, double z) {
        List<UtmPoint> pts = new ArrayList<>();
        for (int j = 0; j < points; j++) {
            pts.add(at(x, y0 + 5 * j, z));
        }
        Beacon b = new Beacon(9, 0, state, landing, Beacon.NO_UAV, 10f, (float) speed, 0, pts);
        long dataTime = 10 * SECOND - Math.round(lagSeconds * SECOND);
        return new HeardBeacon(b, dataTime, dataTime);
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', textBlock = """
        # case                            |state       |land |v  |y0 |n |lag|z |own|risk
        normal, there at the same time    |NORMAL      |false|10 |-30|12|0  |30|10 |true
        normal, the other 2.5 s later     |NORMAL      |false|10 |-60|12|0  |30|10 |false
        other slow: space only            |NORMAL      |false|0.5|-60|12|0  |30|10 |true
        own slow: space only              |NORMAL      |false|10 |-60|12|0  |30|0.5|true
        other sends one point: space only |NORMAL      |false|10 |-5 |1 |0  |30|10 |true
        other moving aside: space only    |MOVING_ASIDE|false|10 |-60|12|0  |30|10 |true
        other overtaking: space only      |OVERTAKING  |false|10 |-60|12|0  |30|10 |true
        other landing                     |NORMAL      |true |10 |-30|12|0  |30|10 |false
        other 60 m higher                 |NORMAL      |false|10 |-30|12|0  |90|10 |false
        other 49 m higher                 |NORMAL      |false|10 |-30|12|0  |79|10 |true
        stand still 15 m from the path    |STAND_STILL |false|0  |15 |5 |0  |30|10 |true
        stand still 25 m off, path on mine|STAND_STILL |false|0  |-25|12|0  |30|10 |false
        go on please 25 m off, risk on mine|GO_ON_PLEASE|false|0  |-25|6 |0  |30|10 |false
        exactly 20 m off: not below 20    |STAND_STILL |false|0  |20 |1 |0  |30|10 |false
        other data 2.5 s older: times match|NORMAL      |false|10 |-60|12|2.5|30|10 |true
        """)
    void riskTruthTable(String name, ProtocolState state, boolean landing, double speed,
            double y0, int n, double lag, double z, double ownSpeed, boolean risk) {
        Optional<UtmPoint> r = DETECTOR.firstConflict(own(ownSpeed),
                other(state, landing, speed, 30, y0, n, lag, z));
        assertThat(r.isPresent()).as(name).isEqualTo(risk);
        r.ifPresent(p -> assertThat(p.y()).isEqualTo(Fixtures.Y0));  // an own point
    }

    @ParameterizedTest(name = "far apart: {0} m")
    @CsvSource({"500", "5000"})
    void farApartNeverClashes(double x) {
        assertThat(DETECTOR.firstConflict(own(10),
                other(ProtocolState.MOVING_ASIDE, false, 10, x, -30, 12, 0, 30))).isEmpty();
    }
}
