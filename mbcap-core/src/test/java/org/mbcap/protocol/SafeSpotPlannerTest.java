package org.mbcap.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.mbcap.protocol.Fixtures.at;

import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.mbcap.geo.UtmPoint;

/** Paper §4.5, Eq. 3-5, Figs. 9-10; reference §6. */
class SafeSpotPlannerTest {

    private static final SafeSpotPlanner E = new SafeSpotPlanner(MbcapParams.MBCAP_E);
    /** The other UAV stands at the origin; its next waypoint is 200 m east. */
    private static final List<UtmPoint> EAST = List.of(at(0, 0), at(200, 0));
    /** As EAST, then a 90 degree left turn to the north. */
    private static final List<UtmPoint> EAST_THEN_NORTH = List.of(at(0, 0), at(200, 0),
            at(200, 200));

    private static void assertAt(Optional<UtmPoint> spot, double dx, double dy) {
        assertThat(spot).isPresent();
        assertThat(spot.get().x() - Fixtures.X0).isCloseTo(dx, within(1e-9));
        assertThat(spot.get().y() - Fixtures.Y0).isCloseTo(dy, within(1e-9));
    }

    @ParameterizedTest(name = "{0} m beside the path: stays")
    @CsvSource({"7.6", "30", "-12"})
    void aUavOffThePathStays(double dy) {
        assertThat(E.safeSpot(at(100, dy), EAST, 10)).isEmpty();
    }

    @Test
    void aUavBeyondTheSegmentEndsStays() {
        assertThat(E.safeSpot(at(260, 1), EAST, 10)).isEmpty();
        assertThat(E.safeSpot(at(-30, 1), EAST, 10)).isEmpty();
    }

    @ParameterizedTest(name = "{0} m beside the path -> {1} m")
    @CsvSource({"3, 7.6", "-3, -7.6", "7.5, 7.6", "0, -7.6"})
    void aUavOnThePathMovesDsPlusATenthBesideIt(double dy, double expected) {
        // ds = 2 * 2.5 + 1.5 + 1 = 7.5 m (Eq. 5); dist == ds still moves (reference §6).
        Optional<UtmPoint> spot = E.safeSpot(at(100, dy, 33), EAST, 10);
        assertAt(spot, 100, expected);
        assertThat(spot.get().z()).isEqualTo(33);
    }

    @Test
    void onTheInnerSideOfACornerItCrossesToTheOuterSide() {
        // 10 m inside the left turn, 20 m before it: the cut (dc = 15 m at 10 m/s) passes here.
        assertAt(E.safeSpot(at(180, 10), EAST_THEN_NORTH, 10), 180, -7.6);
        // Inside the corner, beside the second leg: crosses that leg to its outer side.
        assertAt(E.safeSpot(at(190, 30), EAST_THEN_NORTH, 10), 207.6, 30);
    }

    @Test
    void onTheInnerSideAtLowSpeedTheCornerIsNotCutSoItStepsAsideOnItsSide() {
        // At 1 m/s the turn starts 0.6 m before the waypoint: no corner cut to fear.
        assertAt(E.safeSpot(at(180, 3), EAST_THEN_NORTH, 1), 180, 7.6);
    }

    @Test
    void onTheOuterSideOfACornerItStaysOnItsSide() {
        assertAt(E.safeSpot(at(180, -3), EAST_THEN_NORTH, 10), 180, -7.6);
    }

    @Test
    void nextToAnInnerWaypointItIsPushedAwayRadially() {
        Optional<UtmPoint> spot = E.safeSpot(at(203, -3), EAST_THEN_NORTH, 1);
        assertThat(spot).isPresent();
        assertThat(spot.get().distance2d(at(200, 0))).isCloseTo(7.6, within(1e-9));
        assertThat(spot.get().x() - Fixtures.X0).isGreaterThan(200);
        assertThat(spot.get().y() - Fixtures.Y0).isLessThan(0);
    }

    @Test
    void withoutAPathItCannotDecideAndStays() {
        assertThat(E.safeSpot(at(0, 0), List.of(at(0, 1)), 10)).isEmpty();
        assertThat(E.safeSpot(at(0, 0), List.of(), 10)).isEmpty();
    }

    @Test
    void mbcapIMovesTwentyMetresAside() {
        SafeSpotPlanner i = new SafeSpotPlanner(MbcapParams.MBCAP_I);
        assertAt(i.safeSpot(at(100, 3), EAST, 10), 100, 20.1);
    }

    @Test
    void theSpotIsSafeFromEverySegment() {
        List<UtmPoint> zigzag = List.of(at(0, 0), at(100, 0), at(100, 12), at(0, 12),
                at(0, 24));
        Optional<UtmPoint> spot = E.safeSpot(at(50, 6), zigzag, 5);
        assertThat(spot).isPresent();
        for (int i = 0; i + 1 < zigzag.size(); i++) {
            assertThat(org.mbcap.geo.PlanarGeometry.distanceToSegment(spot.get(), zigzag.get(i),
                    zigzag.get(i + 1))).isGreaterThan(7.5);
        }
    }
}
