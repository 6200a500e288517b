package org.mbcap.sim.radio;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

class AirtimeTest {

    /** Values of 20 µs + 4 µs·floor((len + 61)/3), reference §7.4 step 3. */
    @ParameterizedTest(name = "{0} bytes take {1} µs")
    @CsvSource({
        "0, 100",       // floor(61/3) = 20 symbols
        "1, 100",       // 62/3 still 20: the floor, not a ceiling
        "2, 104",       // 63/3 = 21
        "40, 152",      // a beacon with no point: floor(101/3) = 33
        "328, 536",     // an MBCAP-e beacon of 12 points: floor(389/3) = 129
        "448, 696",     // 17 points: floor(509/3) = 169
        "640, 952",     // an MBCAP-i beacon, 50 float points: floor(701/3) = 233
        "1472, 2064"    // the largest datagram: floor(1533/3) = 511
    })
    void airtimeFollowsTheReferenceFormula(int bytes, long micros) {
        assertThat(Airtime.nanos(bytes)).isEqualTo(micros * 1000);
    }

    @ParameterizedTest
    @ValueSource(ints = {-1, 1473})
    void payloadsOutsideOneDatagramAreRejected(int bytes) {
        assertThatThrownBy(() -> Airtime.nanos(bytes))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("1472");
    }
}
