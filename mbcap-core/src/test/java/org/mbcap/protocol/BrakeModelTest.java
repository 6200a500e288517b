package org.mbcap.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** Reference §1.3: the piecewise linear brake fits. */
class BrakeModelTest {

    @ParameterizedTest(name = "LOITER fit at {0} m/s: {1} m")
    @CsvSource({"0, 0", "1, 2.34", "4.99, 13.3524", "5, 13.38", "7.5, 14.83", "10, 19.33",
        "15, 28.33"})
    void loiterFitIsTheReferencesPieces(double v, double d) {
        assertThat(BrakeModel.LOITER_FIT.stoppingDistance(v)).isCloseTo(d, within(1e-9));
    }

    @Test
    void loiterFitIsContinuousAtItsBreakpoints() {
        BrakeModel m = BrakeModel.LOITER_FIT;
        for (double v : new double[] {5, 7.5}) {
            assertThat(m.stoppingDistance(v - 1e-9)).isCloseTo(m.stoppingDistance(v),
                    within(1e-6));
        }
    }

    @Test
    void stoppingDistanceIsNeverNegative() {
        assertThat(BrakeModel.BRAKE_FIT.stoppingDistance(0.01)).isZero();
    }

    @Test
    void rejectsUnorderedPieces() {
        assertThatThrownBy(() -> new BrakeModel(List.of(new BrakeModel.Piece(0, 1, 0),
                new BrakeModel.Piece(0, 2, 0)))).hasMessageContaining("ordered");
        assertThatThrownBy(() -> new BrakeModel(List.of(new BrakeModel.Piece(1, 1, 0))))
                .hasMessageContaining("0 m/s");
    }
}
