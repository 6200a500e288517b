package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.mbcap.geo.GeoPoint;

class MissionItemTest {

    @ParameterizedTest
    @CsvSource({"0, 0, false", "-0.0, 0, false", "0, -0.0, false", "39.48, 0, true",
        "0, -0.34, true", "39.48, -0.34, true"})
    void hasCoordinatesUnlessLatitudeAndLongitudeAreBothZero(double lat, double lon,
            boolean expected) {
        MissionItem item = MissionItem.of(MissionCommand.LAND, MissionFrame.GLOBAL_RELATIVE_ALT,
                new GeoPoint(lat, lon, 0));
        assertThat(item.hasCoordinates()).isEqualTo(expected);
    }

    @Test
    void ofGivesZeroParametersAndAutocontinue() {
        GeoPoint position = new GeoPoint(39.48, -0.34, 20);
        assertThat(MissionItem.of(MissionCommand.WAYPOINT, MissionFrame.GLOBAL, position))
                .isEqualTo(new MissionItem(MissionCommand.WAYPOINT, MissionFrame.GLOBAL,
                        position, 0, 0, 0, 0, true));
    }

    @ParameterizedTest
    @ValueSource(doubles = {Double.NaN, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY})
    void nonFiniteParameterIsRejected(double bad) {
        GeoPoint position = new GeoPoint(0, 0, 0);
        assertThatThrownBy(() -> new MissionItem(MissionCommand.WAYPOINT, MissionFrame.GLOBAL,
                position, 0, 0, 0, bad, true))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("param4");
    }

    @Test
    void missingPositionIsRejected() {
        assertThatThrownBy(() -> MissionItem.of(MissionCommand.WAYPOINT, MissionFrame.GLOBAL, null))
                .isInstanceOf(NullPointerException.class)
                .hasMessageContaining("position");
    }
}
