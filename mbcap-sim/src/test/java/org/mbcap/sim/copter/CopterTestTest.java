package org.mbcap.sim.copter;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The virtual copter against the real ArduCopter SITLs (issue 18, docs/copter-test): every
 * measured figure each profile is compared with is within 15 % of the measured mean, or, where
 * the measured runs themselves spread by more than that, within 15 % of their range.
 */
class CopterTestTest {

    @ParameterizedTest(name = "{0}")
    @CsvSource({"arducopter-3.5", "arducopter-4"})
    void everyMeasuredQuantityIsWithinFifteenPercent(String name) {
        VehicleProfile p = VehicleProfile.byName(name).orElseThrow();
        List<CopterTest.Row> rows = CopterTest.run(p, 0.05);
        List<CopterTest.Row> measured = rows.stream().filter(r -> r.measured().isPresent())
                .toList();
        // Stops (BRAKE, LOITER) and the acceleration before them at 8 speeds, 9 corners, the
        // take-off, LAND and the GUIDED move: at least 80 figures each.
        assertThat(measured).hasSizeGreaterThan(80);
        for (CopterTest.Row r : measured) {
            assertThat(r.verdict()).as("%s %s %s: ours %.2f, measured %.2f", r.dataSet(),
                    r.manoeuvre(), r.quantity(), r.ours(), r.measured().get().mean())
                    .isIn(CopterTest.Verdict.WITHIN, CopterTest.Verdict.WITHIN_RUNS);
        }
        long byRange = measured.stream()
                .filter(r -> r.verdict() == CopterTest.Verdict.WITHIN_RUNS).count();
        assertThat(byRange).as("rows that pass only by the runs' range").isLessThanOrEqualTo(2);
    }

    @Test
    void theVerdictTakesTheMeanTheFloorAndTheRunsRangeIntoAccount() {
        MeasuredArduCopter.Figure tight = new MeasuredArduCopter.Figure(10, 0.1, 9.9, 10.1, 3,
                "m");
        assertThat(CopterTest.verdict(11.4, Optional.of(tight), 0))
                .isEqualTo(CopterTest.Verdict.WITHIN);
        assertThat(CopterTest.verdict(11.6, Optional.of(tight), 0))
                .isEqualTo(CopterTest.Verdict.OFF);
        MeasuredArduCopter.Figure tiny = new MeasuredArduCopter.Figure(0.06, 0.01, 0.05, 0.07,
                3, "m");
        assertThat(CopterTest.verdict(0.3, Optional.of(tiny), 0.4))
                .isEqualTo(CopterTest.Verdict.WITHIN);
        assertThat(CopterTest.verdict(0.3, Optional.of(tiny), 0))
                .isEqualTo(CopterTest.Verdict.OFF);
        MeasuredArduCopter.Figure split = new MeasuredArduCopter.Figure(3.7, 0.6, 3.3, 4.4, 3,
                "s");
        assertThat(CopterTest.verdict(4.6, Optional.of(split), 0))
                .isEqualTo(CopterTest.Verdict.WITHIN_RUNS);
        assertThat(CopterTest.verdict(5.3, Optional.of(split), 0))
                .isEqualTo(CopterTest.Verdict.OFF);
        assertThat(CopterTest.verdict(Double.NaN, Optional.of(tight), 0))
                .isEqualTo(CopterTest.Verdict.OFF);
        assertThat(CopterTest.verdict(1, Optional.empty(), 0))
                .isEqualTo(CopterTest.Verdict.NO_FIGURE);
    }

    @Test
    void theShippedDataHasTheFiguresTheIssueQuotes() {
        MeasuredArduCopter d = MeasuredArduCopter.get();
        // Issue 18's table: BRAKE from 10 m/s 10.4 m (3.5.7) and 20.3 m (4.7).
        assertThat(d.figure("3.5.7", "stop", "BRAKE", "10", "d_stop_m").orElseThrow().mean())
                .isEqualTo(10.389);
        assertThat(d.figure("4.7", "stop", "BRAKE", "10", "d_stop_m").orElseThrow().mean())
                .isEqualTo(20.281);
        assertThat(d.figure("4.7", "accel_from_hover", "15", "t90_s")).isEmpty();
        assertThat(d.parameter("3.5.7", "WPNAV_ACCEL")).contains(100.0);
    }

    @Test
    void csvHasAHeaderAndOneLinePerRow() {
        VehicleProfile p = VehicleProfile.ARDUCOPTER_3_5;
        List<CopterTest.Row> rows = List.of(new CopterTest.Row("3.5.7", "BRAKE from 10 m/s",
                "stop distance", "m", 9.88, Optional.of(new MeasuredArduCopter.Figure(10.39,
                        0.36, 10.0, 10.7, 3, "m")), 0, CopterTest.Verdict.WITHIN));
        assertThat(CopterTestReport.csv(p, rows)).isEqualTo(CopterTestReport.HEADER + "\n"
                + "arducopter-3.5,3.5.7,BRAKE from 10 m/s,stop distance,m,9.88,10.39,10.00,"
                + "10.70,3,-4.9,within 15 %\n");
    }
}
