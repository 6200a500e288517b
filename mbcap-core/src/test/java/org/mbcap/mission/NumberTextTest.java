package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

class NumberTextTest {

    @ParameterizedTest
    @CsvSource({"0, 0", "-0.0, -0", "20, 20", "-3, -3", "39.482594, 39.482594",
        "1.0E-5, 0.00001", "0.1, 0.1", "1.0E20, 100000000000000000000"})
    void formatsWithoutExponentAndIntegersAsIntegers(double value, String expected) {
        assertThat(NumberText.format(value)).isEqualTo(expected);
    }

    @ParameterizedTest
    @ValueSource(doubles = {-0.0, 0.1, 1.0 / 3, -179.99999999999997, 4.9E-324, 1.0E15 + 0.5,
        1.7976931348623157E308, 39.4825940000001})
    void formattedValueParsesBackExactly(double value) {
        double parsed = NumberText.decimal(NumberText.format(value)).orElseThrow();
        assertThat(Double.doubleToRawLongBits(parsed))
                .isEqualTo(Double.doubleToRawLongBits(value));
    }

    @ParameterizedTest
    @ValueSource(strings = {"NaN", "nan", "Infinity", "-Infinity", "inf", "0x1p3", "1d", "1f",
        "1e400", "", " 1", "1 ", "1,5", "--1", ".", "e5", "1e", "1.2.3"})
    void rejectsWhatIsNotAFiniteDecimal(String text) {
        assertThat(NumberText.decimal(text)).isEmpty();
    }

    @ParameterizedTest
    @CsvSource({"16, 16", "+3, 3", "-1, -1", "007, 7"})
    void parsesIntegers(String text, int expected) {
        assertThat(NumberText.integer(text)).hasValue(expected);
    }

    @ParameterizedTest
    @ValueSource(strings = {"16.0", "1e2", "", "x", "9999999999", "0x10"})
    void rejectsWhatIsNotAShortInteger(String text) {
        assertThat(NumberText.integer(text)).isEmpty();
    }
}
