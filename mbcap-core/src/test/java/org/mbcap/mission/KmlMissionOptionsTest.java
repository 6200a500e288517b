package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.mbcap.mission.KmlMissionOptions.MissionEnd;

class KmlMissionOptionsTest {

    @Test
    void defaultsAreTheReferenceSettings() {
        assertThat(KmlMissionOptions.DEFAULTS)
                .isEqualTo(new KmlMissionOptions(5, MissionEnd.UNMODIFIED, 0));
    }

    @Test
    void withersChangeOneSetting() {
        KmlMissionOptions options = KmlMissionOptions.DEFAULTS.withMinimumAltitude(10)
                .withMissionEnd(MissionEnd.RTL).withWaypointDelay(2.5);
        assertThat(options).isEqualTo(new KmlMissionOptions(10, MissionEnd.RTL, 2.5));
    }

    @ParameterizedTest
    @ValueSource(doubles = {0, -1, Double.NaN, Double.POSITIVE_INFINITY})
    void minimumAltitudeMustBePositiveSoTheTakeoffClimbs(double altitude) {
        assertThatThrownBy(() -> KmlMissionOptions.DEFAULTS.withMinimumAltitude(altitude))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("minimum altitude");
    }

    @ParameterizedTest
    @ValueSource(doubles = {-0.5, Double.NaN, Double.POSITIVE_INFINITY})
    void waypointDelayMustNotBeNegative(double delay) {
        assertThatThrownBy(() -> KmlMissionOptions.DEFAULTS.withWaypointDelay(delay))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("waypoint delay");
    }
}
