package org.mbcap.sim.export;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class NiceScaleTest {

    @ParameterizedTest
    @CsvSource({
        // lo,   hi,     ticks, min,  max,   step
        "0,      9.3,    6,     0,    10,    2",
        "0,      2.9,    6,     0,    3,     1",
        "0.013,  0.092,  5,     0,    0.1,   0.02",
        "-37,    412,    8,     -100, 500,   100",
        "728000, 728480, 9,     728000, 728500, 50",
        "5,      5,      6,     4.4,  5.6,   0.2",
    })
    void coversTheRangeWithNiceSteps(double lo, double hi, int ticks, double min, double max,
            double step) {
        NiceScale s = NiceScale.covering(lo, hi, ticks);
        assertThat(s.step()).isCloseTo(step, within(1e-12));
        assertThat(s.min()).isCloseTo(min, within(1e-9));
        assertThat(s.max()).isCloseTo(max, within(1e-9));
    }

    @ParameterizedTest
    @CsvSource({"180, 100", "0.37, 0.2", "5, 5", "49.9, 20", "2500, 2000"})
    void niceFloorNeverExceedsItsArgument(double x, double expected) {
        assertThat(NiceScale.niceFloor(x)).isCloseTo(expected, within(1e-12));
    }

    @ParameterizedTest
    @CsvSource({"0.02, 0.06, 0.06", "0.5, 1.5, 1.5", "100, 4372100, 4372100", "2, -0, 0"})
    void labelsCarryTheDecimalsTheStepNeeds(double step, double value, String label) {
        assertThat(new NiceScale(0, 1, step).label(value)).isEqualTo(label);
    }

    @Property(tries = 300)
    void ticksCoverTheDataAndAreEvenlySpaced(
            @ForAll @DoubleRange(min = -1e6, max = 1e6) double lo,
            @ForAll @DoubleRange(min = 0.01, max = 1e6) double span) {
        NiceScale s = NiceScale.covering(lo, lo + span, 7);
        double slack = 1e-9 * Math.max(Math.abs(lo), span);
        assertThat(s.min()).isLessThanOrEqualTo(lo + slack);
        assertThat(s.max()).isGreaterThanOrEqualTo(lo + span - slack);
        assertThat(s.ticks().size()).isBetween(3, 13);
        double mantissa = s.step() / Math.pow(10, Math.floor(Math.log10(s.step())));
        assertThat(Math.round(mantissa * 1000) / 1000.0).isIn(1.0, 2.0, 5.0);
    }
}
