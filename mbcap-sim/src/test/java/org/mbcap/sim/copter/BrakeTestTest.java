package org.mbcap.sim.copter;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.mbcap.protocol.BrakeModel;

/**
 * The paper's Fig. 4 measurement on the virtual copter (reference Decision 2 as revised: the
 * copter stops like ArduCopter; the preset's fit is only compared with, and a fit of the
 * copter's own can be made).
 */
class BrakeTestTest {

    private static final VehicleProfile OLD = VehicleProfile.ARDUCOPTER_3_5;

    private static List<Double> speeds() {
        List<Double> speeds = new ArrayList<>();
        for (double v = 2; v <= 15.001; v += 1) {
            speeds.add(v);
        }
        return speeds;
    }

    @ParameterizedTest(name = "dt {0} s")
    @CsvSource({"0.02", "0.05", "0.1"})
    void stopDistanceGrowsWithSpeedAndIsComparedWithTheFitGiven(double dt) {
        List<BrakeTest.Result> results = BrakeTest.run(OLD, OLD.defaults(),
                BrakeModel.LOITER_FIT, speeds(), dt);
        assertThat(results).hasSize(speeds().size());
        for (int i = 0; i < results.size(); i++) {
            BrakeTest.Result r = results.get(i);
            assertThat(r.fitDistance()).isEqualTo(BrakeModel.LOITER_FIT.stoppingDistance(
                    r.speed()));
            assertThat(r.relativeError()).isCloseTo(r.measuredDistance() / r.fitDistance() - 1,
                    within(1e-12));
            if (i > 0) {
                assertThat(r.measuredDistance()).isGreaterThan(results.get(i - 1)
                        .measuredDistance());
            }
        }
    }

    @Test
    void theOldAutopilotStopsMuchShorterThanThePresetsLoiterFitSays() {
        // ArduCopter 3.5.7 stops from 10 m/s in BRAKE within about 10.4 m (docs/copter-test);
        // the LOITER-era fit of the MBCAP-e preset says 19.3 m.
        BrakeTest.Result r = BrakeTest.measure(OLD, OLD.defaults(), BrakeModel.LOITER_FIT, 10,
                0.05);
        assertThat(r.measuredDistance()).isBetween(8.0, 12.0);
        assertThat(r.relativeError()).isLessThan(-0.3);
    }

    @Test
    void stopDistanceIncludesTheCommandLatency() {
        CopterConfig slow = OLD.defaults().toBuilder().commandLatency(1.0).build();
        BrakeTest.Result quick = BrakeTest.measure(OLD, OLD.defaults(), BrakeModel.LOITER_FIT,
                10, 0.05);
        BrakeTest.Result late = BrakeTest.measure(OLD, slow, BrakeModel.LOITER_FIT, 10, 0.05);
        // 0.98 s more at 10 m/s before the stop begins.
        assertThat(late.measuredDistance() - quick.measuredDistance()).isCloseTo(9.8,
                within(0.2));
    }

    @Test
    void aFitOfItsOwnReproducesTheMeasurements() {
        List<BrakeTest.Result> results = BrakeTest.run(OLD, OLD.defaults(),
                BrakeModel.LOITER_FIT, speeds(), 0.05);
        BrakeModel own = BrakeTest.fit(results);
        assertThat(own.pieces()).extracting(BrakeModel.Piece::fromSpeed)
                .containsExactly(0.0, 5.0, 10.0);
        for (BrakeTest.Result r : results) {
            assertThat(own.stoppingDistance(r.speed())).as("at %.0f m/s", r.speed())
                    .isCloseTo(r.measuredDistance(), within(0.08 * r.measuredDistance()));
        }
    }

    @Test
    void aCopterThatCannotFlyFasterIsMeasuredAtItsTopSpeedAndFittedBelowIt() {
        // 4.7's SITL quad tops out at 10 m/s at ANGLE_MAX 30 deg: no band from 10 m/s.
        VehicleProfile p = VehicleProfile.ARDUCOPTER_4;
        List<BrakeTest.Result> results = BrakeTest.run(p, p.defaults(), BrakeModel.LOITER_FIT,
                speeds(), 0.05);
        assertThat(results.get(results.size() - 1).speed()).isCloseTo(10, within(0.1));
        assertThat(BrakeTest.fit(results).pieces()).extracting(BrakeModel.Piece::fromSpeed)
                .containsExactly(0.0, 5.0);
    }

    @Test
    void csvHasTheFigureFourHeaderAndOneRowPerSpeed() {
        List<BrakeTest.Result> results = List.of(new BrakeTest.Result(2, 5.2, 5.1, 0.0196),
                new BrakeTest.Result(10, 20.1, 19.33, 0.0398));
        String csv = BrakeTestCsv.toCsv(results);
        assertThat(csv).isEqualTo("speed_ms,measured_m,fit_m,error_pct\n"
                + "2.00,5.200,5.100,1.96\n"
                + "10.00,20.100,19.330,3.98\n");
    }
}
