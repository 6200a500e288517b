package org.mbcap.sim.radio;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class RangeModelTest {

    @ParameterizedTest(name = "PER({0} m) = {1}")
    @CsvSource({
        "0, 0",
        "100, 0.008730",    // 5.335e-3 + 3.395e-3
        "500, 0.150350",    // 0.133375 + 0.016975
        "1000, 0.567450",   // the reference's "about 0.57 at 1000 m"
        "1300, 0.945750",
        "1400, 1",          // clamped beyond the range
        "5000, 1"
    })
    void theFiveGigahertzFitGivesThePacketErrorRate(double distance, double per) {
        assertThat(Wifi5GhzFit.packetErrorRate(distance)).isCloseTo(per, within(1e-6));
        assertThat(RangeModel.WIFI_5GHZ.lossProbability(distance, 800))
                .isCloseTo(per, within(1e-6));
    }

    @Test
    void theFiveGigahertzRangeIsWherePerReachesOne() {
        assertThat(Wifi5GhzFit.RANGE).isCloseTo(1337.6, within(0.1));
        assertThat(Wifi5GhzFit.packetErrorRate(Wifi5GhzFit.RANGE)).isCloseTo(1.0, within(1e-12));
        assertThat(Wifi5GhzFit.packetErrorRate(Wifi5GhzFit.RANGE - 1)).isLessThan(1.0);
        assertThat(RangeModel.WIFI_5GHZ.audibleRange(800)).isEqualTo(Wifi5GhzFit.RANGE);
    }

    @Test
    void negativeOrUnknownDistancesAreRejected() {
        assertThatThrownBy(() -> Wifi5GhzFit.packetErrorRate(-1))
                .isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> Wifi5GhzFit.packetErrorRate(Double.NaN))
                .isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void theFixedRangeIsInclusiveAndSharp() {
        assertThat(RangeModel.FIXED_RANGE.lossProbability(800, 800)).isZero();
        assertThat(RangeModel.FIXED_RANGE.lossProbability(800.001, 800)).isEqualTo(1.0);
        assertThat(RangeModel.FIXED_RANGE.audibleRange(800)).isEqualTo(800);
    }

    @Test
    void unrestrictedLosesNothingAtAnyDistance() {
        assertThat(RangeModel.UNRESTRICTED.lossProbability(1e7, 800)).isZero();
        assertThat(RangeModel.UNRESTRICTED.audibleRange(800)).isInfinite();
    }
}
