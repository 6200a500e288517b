package org.mbcap.sim.copter;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** Parameters by ArduPilot name and unit (mavlink-notes §2.7), for the SITL layer. */
class ParamsTest {

    private static VirtualCopter copter() {
        return Flight.over(CopterConfig.ARDUCOPTER_DEFAULTS, Wind.CALM, 0.05,
                Flight.at(3000, 0)).copter;
    }

    @ParameterizedTest(name = "{0} = {1}")
    @CsvSource({"WPNAV_SPEED, 1000", "WPNAV_ACCEL, 250", "WPNAV_RADIUS, 200",
        "WPNAV_SPEED_UP, 250", "WPNAV_SPEED_DN, 150", "LAND_SPEED, 50", "RTL_ALT, 1500",
        "ANGLE_MAX, 3000", "WPNAV_JERK, 1", "DISARM_DELAY, 10", "SIM_WIND_SPD, 0",
        "SIM_WIND_DIR, 180"})
    void readsArduCopterDefaultsInArduPilotUnits(String name, double value) {
        assertThat(copter().param(name)).hasValue(value);
    }

    @Test
    void everyListedNameCanBeRead() {
        VirtualCopter c = copter();
        for (String name : VirtualCopter.paramNames()) {
            assertThat(c.param(name)).as(name).isPresent();
        }
        assertThat(VirtualCopter.paramNames()).contains("WPNAV_SPEED", "ANGLE_MAX",
                "SIM_WIND_SPD");
    }

    @Test
    void unknownNamesAndUnsupportedValuesAreRefused() {
        VirtualCopter c = copter();
        assertThat(c.param("NO_SUCH_PARAM")).isEmpty();
        assertThat(c.setParam("NO_SUCH_PARAM", 1)).isFalse();
        assertThat(c.setParam("WPNAV_SPEED", 2000)).isFalse();
        assertThat(c.setParam("WPNAV_SPEED", Double.NaN)).isFalse();
        assertThat(c.setParam("SIM_WIND_SPD", -1)).isFalse();
        assertThat(c.setParam(null, 1)).isFalse();
        assertThat(c.param("WPNAV_SPEED")).hasValue(1000.0);
    }

    @Test
    void settingWpnavSpeedInFlightChangesTheSpeedAtOnce() {
        Flight f = new Flight(copter(), 0.05);
        f.takeOff();
        f.run(20);
        assertThat(f.copter.setParam("WPNAV_SPEED", 500)).isTrue();
        assertThat(f.copter.param("WPNAV_SPEED")).hasValue(500.0);
        f.run(20);
        assertThat(f.copter.trueGroundSpeed()).isCloseTo(5, within(0.02));
    }

    @Test
    void settingWindParametersPushesTheCopter() {
        Flight f = new Flight(copter(), 0.05);
        f.takeOff();
        f.run(20);
        assertThat(f.copter.setParam("SIM_WIND_DIR", 90)).isTrue();
        assertThat(f.copter.setParam("SIM_WIND_SPD", 20)).isTrue();
        f.run(30);
        assertThat(f.copter.trueGroundSpeed()).isCloseTo(2, within(0.2));
        assertThat(f.copter.wind()).isEqualTo(new Wind(90, 20));
    }

    @Test
    void settingAngleMaxChangesHowMuchAirSpeedTheCopterCanHold() {
        VirtualCopter c = copter();
        double before = c.config().maxAirSpeed();
        assertThat(c.setParam("ANGLE_MAX", 4500)).isTrue();
        assertThat(c.config().angleMaxDeg()).isEqualTo(45.0);
        assertThat(c.config().maxAirSpeed() / before).isCloseTo(
                Math.sqrt(1 / Math.tan(Math.toRadians(30))), within(1e-9));
    }

    @Test
    void settingTheRadiusAndLandSpeedUsesCentimetres() {
        VirtualCopter c = copter();
        assertThat(c.setParam("WPNAV_RADIUS", 350)).isTrue();
        assertThat(c.setParam("LAND_SPEED", 30)).isTrue();
        assertThat(c.config().wpRadius()).isEqualTo(3.5);
        assertThat(c.config().landSpeed()).isCloseTo(0.3, within(1e-12));
    }
}
