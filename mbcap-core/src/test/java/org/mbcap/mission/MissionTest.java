package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.mbcap.geo.GeoPoint;

class MissionTest {

    private static final MissionItem TAKEOFF = MissionItem.of(MissionCommand.TAKEOFF,
            MissionFrame.GLOBAL_RELATIVE_ALT, new GeoPoint(39.48, -0.34, 20));

    @Test
    void itemsAreCopiedSoTheCallerCannotChangeTheMission() {
        List<MissionItem> items = new ArrayList<>(List.of(TAKEOFF));
        Mission mission = new Mission(items);
        items.add(TAKEOFF);
        assertThat(mission.items()).hasSize(1);
        assertThatThrownBy(() -> mission.items().add(TAKEOFF))
                .isInstanceOf(UnsupportedOperationException.class);
    }

    @Test
    void missionWithoutItemsIsRejected() {
        assertThatThrownBy(() -> new Mission(List.of()))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("at least one item");
    }

    @ParameterizedTest
    @ValueSource(doubles = {0, -1, Double.NaN, Double.POSITIVE_INFINITY})
    void plannedSpeedMustBePositive(double speed) {
        assertThatThrownBy(() -> new Mission(Optional.empty(), List.of(TAKEOFF),
                Optional.of(speed)))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("planned speed");
    }

    @Test
    void shortConstructorHasNoHomeAndNoSpeed() {
        Mission mission = new Mission(List.of(TAKEOFF));
        assertThat(mission.home()).isEmpty();
        assertThat(mission.plannedSpeed()).isEmpty();
    }
}
