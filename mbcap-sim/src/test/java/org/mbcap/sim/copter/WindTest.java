package org.mbcap.sim.copter;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.mbcap.geo.UtmPoint;

/**
 * Constant wind (reference §7.6) against a mission flown east at 10 m/s: drag acts on the air
 * speed, so the copter keeps its ground speed while the air speed it needs stays within what
 * its lean limit holds ({@link VirtualCopter#maxAirSpeed}), and is pushed back beyond.
 */
class WindTest {

    static VehicleProfile[] profiles() {
        return VehicleProfile.ALL.toArray(new VehicleProfile[0]);
    }

    /** The planned speed: 10 m/s, or what leaves a 30 % margin of air speed. */
    private static double planned(VehicleProfile p) {
        return Math.min(10, 0.7 * maxAir(p));
    }

    /** Takes off in calm air, then the wind starts, as SIM_WIND_* set in flight. */
    private static Flight upInto(VehicleProfile p, Wind wind) {
        Flight f = Flight.over(p, planned(p), Wind.CALM, 0.05, Flight.at(5000, 0));
        f.takeOff();
        f.copter.setParam("SIM_WIND_DIR", wind.fromDeg());
        f.copter.setParam("SIM_WIND_SPD", wind.speed());
        return f;
    }

    /** Flies east for 40 s after take-off; returns {mean ground speed, top, cross-track}. */
    private static double[] cruiseEast(VehicleProfile p, Wind wind) {
        Flight f = upInto(p, wind);
        f.run(60);
        UtmPoint start = f.copter.truePosition();
        double[] top = {0};
        double[] cross = {0};
        f.run(40, c -> {
            top[0] = Math.max(top[0], c.trueGroundSpeed());
            cross[0] = Math.max(cross[0], Math.abs(c.truePosition().y()));
        });
        return new double[] {(f.copter.truePosition().x() - start.x()) / 40, top[0], cross[0]};
    }

    private static double maxAir(VehicleProfile p) {
        return Flight.copter(p, p.defaults(), CopterMission.simple(Flight.HOME, 20,
                java.util.List.of(Flight.at(100, 0)), true), Wind.CALM).maxAirSpeed();
    }

    @ParameterizedTest
    @MethodSource("profiles")
    void aHeadwindBeyondWhatTheAirframeHoldsSlowsTheGroundSpeedToTheDifference(
            VehicleProfile p) {
        double air = maxAir(p);
        double wind = air - 0.5 * planned(p);
        double[] r = cruiseEast(p, new Wind(90, wind));
        assertThat(r[0]).as("%s holds %.1f m/s of air speed", p, air)
                .isCloseTo(0.5 * planned(p), within(0.4));
    }

    @ParameterizedTest
    @MethodSource("profiles")
    void aHeadwindStrongerThanTheAirframeHoldsPushesItBack(VehicleProfile p) {
        double[] r = cruiseEast(p, new Wind(90, maxAir(p) + 3));
        assertThat(r[0]).isCloseTo(-3, within(0.4));
    }

    @ParameterizedTest
    @MethodSource("profiles")
    void tailwindDoesNotMakeItOvershootThePlannedGroundSpeed(VehicleProfile p) {
        double[] r = cruiseEast(p, new Wind(270, 8));
        assertThat(r[0]).isCloseTo(planned(p), within(0.2));
        assertThat(r[1]).isLessThan(planned(p) + 0.3);
    }

    @ParameterizedTest
    @MethodSource("profiles")
    void moderateCrosswindIsCompensatedFully(VehicleProfile p) {
        double[] r = cruiseEast(p, new Wind(0, 4));
        assertThat(r[0]).isCloseTo(planned(p), within(0.2));
        assertThat(r[2]).isLessThan(0.3);
    }

    @ParameterizedTest
    @MethodSource("profiles")
    void brakeHoldsPositionInAWindItCanOvercome(VehicleProfile p) {
        double w = maxAir(p) - 3;
        assertThat(driftWhileHolding(p, new Wind(90, w))).isLessThan(0.3);
        assertThat(driftWhileHolding(p, new Wind(200, w))).isLessThan(0.3);
    }

    @ParameterizedTest
    @MethodSource("profiles")
    void brakeDriftsDownwindInAWindStrongerThanTheCopterCanFly(VehicleProfile p) {
        // 3 m/s more wind than it can fly against: about 3 m/s of drift over 30 s.
        assertThat(driftWhileHolding(p, new Wind(90, maxAir(p) + 3))).isBetween(70.0, 110.0);
    }

    @ParameterizedTest
    @MethodSource("profiles")
    void steeperLeanLimitLetsItHoldAStrongerWind(VehicleProfile p) {
        CopterConfig shallow = p.defaults().toBuilder().angleMaxDeg(30).build();
        CopterConfig steep = p.defaults().toBuilder().angleMaxDeg(45).build();
        double weak = holdingWith(p, shallow, 0).copter.maxAirSpeed();
        double strong = holdingWith(p, steep, 0).copter.maxAirSpeed();
        assertThat(strong).isGreaterThan(weak + 2);
        double wind = (weak + strong) / 2;
        assertThat(drift(holdingWith(p, shallow, wind))).isGreaterThan(15);
        assertThat(drift(holdingWith(p, steep, wind))).isLessThan(0.3);
    }

    /** A copter with {@code c} hovering after a brake, then in a wind from the east. */
    private static Flight holdingWith(VehicleProfile p, CopterConfig c, double wind) {
        CopterMission m = CopterMission.simple(Flight.HOME, Flight.ALTITUDE,
                java.util.List.of(Flight.at(5000, 0)), true);
        Flight f = new Flight(Flight.copter(p, c.withWpSpeed(5), m, Wind.CALM), 0.05);
        f.takeOff();
        f.copter.brake();
        f.run(20);
        f.copter.setParam("SIM_WIND_DIR", 90);
        f.copter.setParam("SIM_WIND_SPD", wind);
        f.run(30);
        return f;
    }

    private static double drift(Flight f) {
        UtmPoint held = f.copter.truePosition();
        f.run(30);
        return held.distance2d(f.copter.truePosition());
    }

    /** Flies east, brakes, waits 30 s and returns the distance moved in the next 30 s. */
    private static double driftWhileHolding(VehicleProfile p, Wind wind) {
        Flight f = upInto(p, wind);
        f.run(20);
        f.copter.brake();
        f.run(30);
        UtmPoint held = f.copter.truePosition();
        f.run(30);
        return held.distance2d(f.copter.truePosition());
    }
}
