package org.mbcap.sim.export;

import static org.assertj.core.api.Assertions.assertThat;

import java.math.BigDecimal;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class DecimalsTest {

    @ParameterizedTest
    @CsvSource({
        "1.5,        3, 1.500",
        "-0.0004,    3, 0.000",
        "-2.25,      1, -2.3",
        "4372100.126, 2, 4372100.13",
        "12,         0, 12",
        "0.000000001, 9, 0.000000001",
        "1.5e12,     2, 1500000000000.00",
    })
    void fixedWritesExactlyTheDecimalsAsked(double v, int digits, String expected) {
        assertThat(Decimals.fixed(v, digits)).isEqualTo(expected);
    }

    @ParameterizedTest
    @CsvSource({"12.50, 2, 12.5", "3.0001, 2, 3", "-0.001, 2, 0", "100, 9, 100",
        "0.25, 9, 0.25"})
    void trimmedDropsTrailingZeros(double v, int digits, String expected) {
        assertThat(Decimals.trimmed(v, digits)).isEqualTo(expected);
    }

    @Property(tries = 2000)
    void fixedIsWithinHalfAUnitAndHasTheDecimalsAsked(
            @ForAll @DoubleRange(min = -2e7, max = 2e7) double v,
            @ForAll @IntRange(min = 0, max = 9) int digits) {
        String s = Decimals.fixed(v, digits);
        BigDecimal written = new BigDecimal(s);
        assertThat(written.scale()).isEqualTo(digits);
        double unit = Math.pow(10, -digits);
        assertThat(Math.abs(written.doubleValue() - v)).isLessThanOrEqualTo(
                unit / 2 + Math.ulp(v) * Math.pow(10, digits) + 1e-12);
    }
}
