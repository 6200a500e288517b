package org.mbcap.sim.copter;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.mbcap.geo.UtmPoint;

class MissionAndConfigTest {

    private static final UtmPoint A = new UtmPoint(10, 20, 30);
    private static final UtmPoint B = new UtmPoint(40, 20, 30);

    @Test
    void missionFromMavItemsKeepsSeqNumbersAndSkipsDoCommands() {
        List<CopterMission.Item> items = List.of(
                new CopterMission.Item(3, CopterMission.NAV_WAYPOINT, 4, Optional.of(B)),
                new CopterMission.Item(1, CopterMission.NAV_TAKEOFF, 0,
                        Optional.of(new UtmPoint(0, 0, 25))),
                new CopterMission.Item(2, CopterMission.NAV_SPLINE_WAYPOINT, 0, Optional.of(A)),
                new CopterMission.Item(4, 178, 2, Optional.empty()),
                new CopterMission.Item(5, CopterMission.NAV_LAND, 0, Optional.empty()),
                new CopterMission.Item(6, CopterMission.NAV_RETURN_TO_LAUNCH, 0,
                        Optional.empty()));
        CopterMission m = CopterMission.fromItems(Flight.HOME, items);
        assertThat(m.legs()).extracting(Leg::seq).containsExactly(1, 2, 3, 5, 6);
        assertThat(m.legs()).extracting(Leg::kind).containsExactly(LegKind.TAKEOFF,
                LegKind.SPLINE_WAYPOINT, LegKind.WAYPOINT, LegKind.LAND,
                LegKind.RETURN_TO_LAUNCH);
        assertThat(m.legs().get(0).altitude()).isEqualTo(25.0);
        assertThat(m.legs().get(2).holdSeconds()).isEqualTo(4.0);
        assertThat(m.legs().get(3).point()).isEmpty();
        assertThat(m.startsWithTakeoff()).isTrue();
        assertThat(m.lastSeq()).isEqualTo(6);
    }

    @Test
    void simpleMissionNumbersTakeOffOneThenWaypointsThenLand() {
        CopterMission m = CopterMission.simple(Flight.HOME, 20, List.of(A, B), true);
        assertThat(m.legs()).extracting(Leg::seq).containsExactly(1, 2, 3, 4);
        assertThat(m.legs().get(3).kind()).isEqualTo(LegKind.LAND);
    }

    @Test
    void badMissionsAreRejected() {
        assertThatThrownBy(() -> new CopterMission(Flight.HOME, List.of(Leg.waypoint(3, A),
                Leg.waypoint(2, B)))).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> Leg.waypoint(0, A)).isInstanceOf(
                IllegalArgumentException.class);
        assertThatThrownBy(() -> new Leg(LegKind.WAYPOINT, 2, Optional.empty(), 0, 0))
                .isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> CopterMission.fromItems(Flight.HOME, List.of(
                new CopterMission.Item(2, CopterMission.NAV_WAYPOINT, 0, Optional.empty()))))
                .isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void defaultsAreArduCopterFourValues() {
        CopterConfig c = CopterConfig.ARDUCOPTER_DEFAULTS;
        assertThat(c.wpSpeed()).isEqualTo(10.0);
        assertThat(c.wpAccel()).isEqualTo(2.5);
        assertThat(c.wpJerk()).isEqualTo(1.0);
        assertThat(c.wpRadius()).isEqualTo(2.0);
        assertThat(c.climbSpeed()).isEqualTo(2.5);
        assertThat(c.descentSpeed()).isEqualTo(1.5);
        assertThat(c.landSpeed()).isEqualTo(0.5);
        assertThat(c.leanAccel()).isCloseTo(5.66, within(0.01));
        assertThat(c.telemetryPeriodNanos()).isEqualTo(250_000_000L);
        // 4.7 acknowledges a command in about 4 ms (docs/copter-test).
        assertThat(c.commandLatencyNanos()).isEqualTo(5_000_000L);
        assertThat(c.missionEnd()).isEqualTo(MissionEnd.HOLD);
        assertThat(c.disarmDelay()).isEqualTo(10.0);
    }

    @Test
    void theOldProfilesDefaultsAreArduCopterThreeFiveValues() {
        CopterConfig c = VehicleProfile.ARDUCOPTER_3_5.defaults();
        assertThat(c.wpSpeed()).isEqualTo(5.0);
        assertThat(c.wpAccel()).isEqualTo(1.0);
        assertThat(c.angleMaxDeg()).isEqualTo(45.0);
        assertThat(c.loiterSpeed()).isEqualTo(5.0);
        assertThat(c.loiterAccel()).isEqualTo(2.5);
        assertThat(VehicleProfile.DEFAULT).isSameAs(VehicleProfile.ARDUCOPTER_3_5);
        assertThat(VehicleProfile.byName("ArduCopter-4")).contains(VehicleProfile.ARDUCOPTER_4);
        assertThat(VehicleProfile.byName("arducopter-3")).isEmpty();
    }

    @Test
    void configRejectsSpeedsOutsideTheModelsRange() {
        assertThatThrownBy(() -> CopterConfig.ARDUCOPTER_DEFAULTS.withWpSpeed(0.5))
                .isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> CopterConfig.ARDUCOPTER_DEFAULTS.withWpSpeed(16))
                .isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> CopterConfig.ARDUCOPTER_DEFAULTS.toBuilder()
                .telemetryLatency(-1).build()).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void windComponentsPointWhereTheAirGoes() {
        Wind fromNorth = new Wind(0, 10);
        assertThat(fromNorth.north()).isCloseTo(-10, within(1e-9));
        assertThat(fromNorth.east()).isCloseTo(0, within(1e-9));
        Wind fromEast = new Wind(90, 4);
        assertThat(fromEast.east()).isCloseTo(-4, within(1e-9));
        assertThatThrownBy(() -> new Wind(0, -1)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new GpsErrorModel(-1, 0, 0))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
