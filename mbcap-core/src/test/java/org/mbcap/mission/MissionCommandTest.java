package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.params.provider.ValueSource;

class MissionCommandTest {

    @ParameterizedTest
    @CsvSource({"22, TAKEOFF", "16, WAYPOINT", "82, SPLINE_WAYPOINT", "21, LAND",
        "20, RETURN_TO_LAUNCH"})
    void mavlinkIdFindsItsCommand(int id, MissionCommand expected) {
        assertThat(MissionCommand.fromId(id)).contains(expected);
        assertThat(expected.id()).isEqualTo(id);
    }

    @ParameterizedTest
    @ValueSource(ints = {-1, 0, 17, 19, 177, 178, 179, 206, Integer.MAX_VALUE})
    void commandsThatChangeThePathBehindTheProtocolAreNotModelled(int id) {
        assertThat(MissionCommand.fromId(id)).isEmpty();
    }

    @ParameterizedTest
    @EnumSource(MissionCommand.class)
    void everyCommandIsFoundByItsOwnId(MissionCommand command) {
        assertThat(MissionCommand.fromId(command.id())).contains(command);
    }
}
