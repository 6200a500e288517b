package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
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
    @ValueSource(ints = {-1, 0, 31, 92, 177, 179, 208, Integer.MAX_VALUE})
    void commandsThatChangeThePathBehindTheProtocolAreNotModelled(int id) {
        assertThat(MissionCommand.fromId(id)).isEmpty();
    }

    @ParameterizedTest
    @CsvSource({"17, NAVIGATION", "18, NAVIGATION", "19, NAVIGATION", "93, NAVIGATION",
        "178, SPEED", "206, PASSIVE", "201, PASSIVE", "2000, PASSIVE", "530, PASSIVE",
        "115, PASSIVE"})
    void whatQgroundcontrolAndMissionPlannerWriteHasARole(int id, MissionCommand.Role role) {
        assertThat(MissionCommand.fromId(id)).get().extracting(MissionCommand::role)
                .isEqualTo(role);
    }

    @Test
    void onlyItemsWithAPlaceOfTheirOwnUseTheirPosition() {
        assertThat(MissionCommand.WAYPOINT.usesPosition()).isTrue();
        assertThat(MissionCommand.SET_ROI.usesPosition()).isTrue();
        assertThat(MissionCommand.SET_CAM_TRIGG_DIST.usesPosition()).isFalse();
        assertThat(MissionCommand.CHANGE_SPEED.usesPosition()).isFalse();
        assertThat(MissionCommand.LOITER_TURNS.fliesToPosition()).isTrue();
        assertThat(MissionCommand.LAND.fliesToPosition()).isFalse();
    }

    @ParameterizedTest
    @EnumSource(MissionCommand.class)
    void everyCommandIsFoundByItsOwnId(MissionCommand command) {
        assertThat(MissionCommand.fromId(command.id())).contains(command);
    }
}
