package org.mbcap.sim.copter;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.mbcap.protocol.BrakeModel;

/** Reference Decision 2: the copter must stop as the MBCAP-e preset's brake fit predicts. */
class BrakeTestTest {

    private static List<Double> speedsTwoToFifteen() {
        List<Double> speeds = new ArrayList<>();
        for (double v = 2; v <= 15.001; v += 0.5) {
            speeds.add(v);
        }
        speeds.add(4.99);
        speeds.add(7.49);
        return speeds;
    }

    @ParameterizedTest(name = "dt {0} s")
    @CsvSource({"0.02", "0.05", "0.1"})
    void brakeStopsWithinTwentyPercentOfTheLoiterFitFromTwoToFifteenMetresPerSecond(
            double dt) {
        List<BrakeTest.Result> results = BrakeTest.run(CopterConfig.ARDUCOPTER_DEFAULTS,
                BrakeModel.LOITER_FIT, speedsTwoToFifteen(), dt);
        assertThat(results).hasSize(speedsTwoToFifteen().size());
        for (BrakeTest.Result r : results) {
            assertThat(r.fitDistance()).isEqualTo(BrakeModel.LOITER_FIT.stoppingDistance(
                    r.speed()));
            assertThat(r.relativeError()).as("at %.2f m/s", r.speed()).isBetween(-0.2, 0.2);
        }
    }

    @Test
    void stopDistanceIncludesTheCommandLatency() {
        CopterConfig slow = CopterConfig.ARDUCOPTER_DEFAULTS.toBuilder().commandLatency(1.0)
                .build();
        BrakeTest.Result quick = BrakeTest.measure(CopterConfig.ARDUCOPTER_DEFAULTS,
                BrakeModel.LOITER_FIT, 10, 0.05);
        BrakeTest.Result late = BrakeTest.measure(slow, BrakeModel.LOITER_FIT, 10, 0.05);
        // 0.9 s more at 10 m/s before the stop begins.
        assertThat(late.measuredDistance() - quick.measuredDistance()).isBetween(8.9, 9.1);
    }

    @Test
    void aFitThatDoesNotMatchShowsAsError() {
        BrakeTest.Result r = BrakeTest.measure(CopterConfig.ARDUCOPTER_DEFAULTS,
                BrakeModel.BRAKE_FIT, 3, 0.05);
        // The later BRAKE fit stops much shorter at low speed than this copter does.
        assertThat(r.relativeError()).isGreaterThan(0.2);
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
