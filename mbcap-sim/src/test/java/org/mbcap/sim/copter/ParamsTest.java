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
    void everyNameOfItsProfileCanBeRead() {
        VirtualCopter c = copter();
        for (String name : VirtualCopter.paramNames(c.profile())) {
            assertThat(c.param(name)).as(name).isPresent();
        }
        assertThat(VirtualCopter.paramNames(c.profile())).contains("WPNAV_SPEED", "ANGLE_MAX",
                "SIM_WIND_SPD", "LOIT_SPEED").doesNotContain("WPNAV_LOIT_SPEED");
    }

    @Test
    void eachGenerationAnswersToItsOwnNamesAndRefusesTheOthersAsTheRealOneDoes() {
        VehicleProfile old = VehicleProfile.ARDUCOPTER_3_5;
        VirtualCopter c35 = Flight.copter(old, old.defaults(), CopterMission.simple(Flight.HOME,
                20, java.util.List.of(Flight.at(100, 0)), true), Wind.CALM);
        assertThat(c35.param("WPNAV_LOIT_SPEED")).hasValue(500.0);
        assertThat(c35.param("WPNAV_SPEED")).hasValue(500.0);
        assertThat(c35.param("ANGLE_MAX")).hasValue(4500.0);
        assertThat(c35.param("LOIT_SPEED")).isEmpty();
        assertThat(c35.setParam("WPNAV_JERK", 2)).isFalse();
        VirtualCopter c4 = copter();
        assertThat(c4.param("LOIT_SPEED")).hasValue(1250.0);
        assertThat(c4.param("WPNAV_LOIT_SPEED")).isEmpty();
        assertThat(c4.setParam("WPNAV_LOIT_MAXA", 100)).isFalse();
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
        assertThat(f.copter.setParam("SIM_WIND_SPD", 6)).isTrue();
        f.run(30);
        // 10 m/s of air speed at most (ANGLE_MAX 30 deg) against 6 m/s: 4 m/s over the ground.
        assertThat(f.copter.trueGroundSpeed()).isCloseTo(4, within(0.3));
        assertThat(f.copter.wind()).isEqualTo(new Wind(90, 6));
    }

    @Test
    void settingAngleMaxChangesHowMuchAirSpeedTheCopterCanHold() {
        VirtualCopter c = copter();
        double before = c.maxAirSpeed();
        assertThat(c.setParam("ANGLE_MAX", 4500)).isTrue();
        assertThat(c.config().angleMaxDeg()).isEqualTo(45.0);
        // 4.7's SITL quad: 10 m/s at 30 deg, about 15 m/s at 45 deg (docs/copter-test).
        assertThat(before).isCloseTo(10.0, within(0.05));
        assertThat(c.maxAirSpeed()).isCloseTo(15.0, within(0.1));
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
