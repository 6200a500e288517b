package org.mbcap.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** Paper Eq. 1 as the reference implements it (§1.7). */
class AccelerationFilterTest {

    private static final long QUARTER_SECOND = 250_000_000L;

    @ParameterizedTest(name = "raw {0} with memory {1} -> {2}")
    @CsvSource({
        "7.0,   1.0,  5.0",    // saturates, not blended
        "-9.0,  1.0,  -5.0",
        "0.19,  3.0,  0.0",    // below 0.2 m/s²: reset, memory gone
        "-0.19, 3.0,  0.0",
        "1.0,   0.0,  0.2",    // 0.2 * 1 + 0.8 * 0
        "1.0,   2.0,  1.8",    // 0.2 * 1 + 0.8 * 2
        "-2.0,  -1.0, -1.2",
    })
    void filterStepFollowsEquation1(double raw, double prev, double expected) {
        assertThat(AccelerationFilter.filter(raw, prev)).isCloseTo(expected, within(1e-12));
    }

    @Test
    void firstSampleGivesZeroThenDifferencesAreFiltered() {
        AccelerationFilter f = new AccelerationFilter();
        assertThat(f.update(5.0, 0)).isZero();
        // +0.5 m/s in 0.25 s is 2 m/s²: 0.2 * 2 = 0.4
        assertThat(f.update(5.5, QUARTER_SECOND)).isCloseTo(0.4, within(1e-12));
        // +0.5 m/s again: 0.2 * 2 + 0.8 * 0.4 = 0.72
        assertThat(f.update(6.0, 2 * QUARTER_SECOND)).isCloseTo(0.72, within(1e-12));
        // constant speed: raw 0, below the threshold: exactly 0
        assertThat(f.update(6.0, 3 * QUARTER_SECOND)).isZero();
    }

    @Test
    void aSampleThatIsNotNewerChangesNothing() {
        AccelerationFilter f = new AccelerationFilter();
        f.update(5.0, QUARTER_SECOND);
        f.update(6.0, 2 * QUARTER_SECOND);
        double before = f.value();
        assertThat(f.update(0.0, 2 * QUARTER_SECOND)).isEqualTo(before);
    }
}
