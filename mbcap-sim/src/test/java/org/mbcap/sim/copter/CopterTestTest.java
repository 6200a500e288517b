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

    /**
     * The rows issue 18's table names, per data set: the BRAKE stops from 10 and 5 m/s, the
     * LOITER stop from 10 m/s, the 90 deg corners at 10 and 5 m/s, hover to 90 % of 10 m/s and
     * arm to 27 m. Each must be strictly within 15 % of the measured mean (not by the runs'
     * range), and the measured figure must be the data file's, not missing.
     */
    @ParameterizedTest(name = "{0} {1} {2}")
    @CsvSource({
        "arducopter-3.5, BRAKE from 10 m/s, stop distance",
        "arducopter-3.5, BRAKE from 10 m/s, stop time",
        "arducopter-3.5, BRAKE from 5 m/s, stop distance",
        "arducopter-3.5, BRAKE from 5 m/s, stop time",
        "arducopter-3.5, LOITER from 10 m/s, stop distance",
        "arducopter-3.5, LOITER from 10 m/s, stop time",
        "arducopter-3.5, 90 deg corner at 10 m/s, closest approach",
        "arducopter-3.5, 90 deg corner at 5 m/s, closest approach",
        "arducopter-3.5, AUTO from hover at 10 m/s, time to 90 %",
        "arducopter-3.5, AUTO from hover at 10 m/s, distance to 90 %",
        "arducopter-3.5, GUIDED take-off to 30 m, arm to 27 m",
        "arducopter-4, BRAKE from 10 m/s, stop distance",
        "arducopter-4, BRAKE from 10 m/s, stop time",
        "arducopter-4, BRAKE from 5 m/s, stop distance",
        "arducopter-4, BRAKE from 5 m/s, stop time",
        "arducopter-4, LOITER from 10 m/s, stop distance",
        "arducopter-4, LOITER from 10 m/s, stop time",
        "arducopter-4, 90 deg corner at 10 m/s, closest approach",
        "arducopter-4, 90 deg corner at 5 m/s, closest approach",
        "arducopter-4, AUTO from hover at 10 m/s, time to 90 %",
        "arducopter-4, AUTO from hover at 10 m/s, distance to 90 %",
        "arducopter-4, GUIDED take-off to 30 m, arm to 27 m"})
    void theIssuesRowsAreStrictlyWithinFifteenPercent(String name, String manoeuvre,
            String quantity) {
        VehicleProfile p = VehicleProfile.byName(name).orElseThrow();
        String set = p.generation() == VehicleProfile.Generation.ARDUCOPTER_3_5 ? "3.5.7"
                : "4.7";
        List<CopterTest.Row> rows = ROWS.computeIfAbsent(name, k -> CopterTest.run(p, 0.05));
        CopterTest.Row r = rows.stream().filter(x -> x.dataSet().equals(set)
                && x.manoeuvre().equals(manoeuvre) && x.quantity().equals(quantity))
                .findFirst().orElseThrow(() -> new AssertionError("no row " + manoeuvre + " "
                        + quantity));
        assertThat(r.measured()).as("a measured figure").isPresent();
        double m = r.measured().get().mean();
        assertThat(r.ours()).as("%s %s %s: ours against measured %.2f", set, manoeuvre,
                quantity, m).isBetween(0.85 * m, 1.15 * m);
        assertThat(r.verdict()).isEqualTo(CopterTest.Verdict.WITHIN);
    }

    /**
     * The issue's "fastest level flight": the air speed each profile's airframe holds at its
     * default ANGLE_MAX against the speed the SITL reached when told 15 m/s (3.5.7 about 15,
     * 4.7 about 10 at 30 deg).
     */
    @ParameterizedTest(name = "{0}")
    @CsvSource({"arducopter-3.5, 3.5.7", "arducopter-4, 4.7"})
    void theFastestLevelFlightIsTheMeasuredOne(String name, String set) {
        VehicleProfile p = VehicleProfile.byName(name).orElseThrow();
        double measured = MeasuredArduCopter.get().figure(set, "stop", "BRAKE", "15",
                "v_at_cmd_mps").orElseThrow().mean();
        double ours = Math.min(15, p.maxAirSpeed(p.defaults().angleMaxDeg()));
        assertThat(ours).as("%s: top speed at WPNAV_SPEED 15 m/s, measured %.2f", name,
                measured).isBetween(0.85 * measured, 1.15 * measured);
    }

    private static final java.util.Map<String, List<CopterTest.Row>> ROWS =
            new java.util.concurrent.ConcurrentHashMap<>();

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
