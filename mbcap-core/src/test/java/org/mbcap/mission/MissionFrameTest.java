package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

class MissionFrameTest {

    @ParameterizedTest
    @CsvSource({"0, GLOBAL", "2, MISSION", "3, GLOBAL_RELATIVE_ALT", "5, GLOBAL_INT",
        "6, GLOBAL_RELATIVE_ALT_INT", "10, GLOBAL_TERRAIN_ALT", "11, GLOBAL_TERRAIN_ALT_INT"})
    void mavlinkIdFindsItsFrame(int id, MissionFrame expected) {
        assertThat(MissionFrame.fromId(id)).contains(expected);
        assertThat(expected.id()).isEqualTo(id);
    }

    @ParameterizedTest
    @ValueSource(ints = {-1, 1, 4, 7, 8, 9, 12, 21})
    void localAndUnknownFramesAreNotModelled(int id) {
        assertThat(MissionFrame.fromId(id)).isEmpty();
    }
}
