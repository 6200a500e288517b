package org.mbcap.sim.export;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mbcap.geo.UtmPoint;

class PredictionErrorTest {

    private static final double HOP = 0.5;
    private static final double SPEED = 10;
    private static final double END = 60;

    /** A UAV flying east at 10 m/s along y = 0 for 60 s, sampled at 4 Hz. */
    private static final UavTrack STRAIGHT = straight(1);

    @Test
    void perfectPredictionsHaveNoError() {
        PredictionErrors e = PredictionError.compute(STRAIGHT, beacons(1, 0, 10, 0.0), HOP);

        assertThat(e.perBeacon()).hasSize(56);
        assertThat(e.perBeacon()).allSatisfy(b -> {
            assertThat(b.max()).isCloseTo(0, within(1e-9));
            assertThat(b.mean()).isCloseTo(0, within(1e-9));
        });
        assertThat(e.perHorizon()).hasSize(10).allSatisfy(h ->
                assertThat(h.max()).isCloseTo(0, within(1e-9)));
    }

    @Test
    void aOneMetreLateralOffsetIsOneMetreAtEveryHorizon() {
        PredictionErrors e = PredictionError.compute(STRAIGHT, beacons(1, 0, 10, 1.0), HOP);

        assertThat(e.perBeacon()).allSatisfy(b -> {
            assertThat(b.max()).isCloseTo(1, within(1e-9));
            assertThat(b.mean()).isCloseTo(1, within(1e-9));
        });
        assertThat(e.perHorizon()).extracting(PredictionErrors.PerHorizon::k)
                .containsExactly(0, 1, 2, 3, 4, 5, 6, 7, 8, 9);
        assertThat(e.perHorizon()).allSatisfy(h -> {
            assertThat(h.max()).isCloseTo(1, within(1e-9));
            assertThat(h.mean()).isCloseTo(1, within(1e-9));
            assertThat(h.horizon()).isCloseTo(h.k() * HOP, within(1e-12));
        });
    }

    @Test
    void pointsOutsideTheRealPathsTimeSpanAreIgnored() {
        List<BuiltBeacon> beacons = List.of(
                beacon(1, 58, 10, 1.0),
                beacon(1, 61, 10, 1.0),
                beacon(1, -2, 10, 1.0));

        PredictionErrors e = PredictionError.compute(STRAIGHT, beacons, HOP);

        assertThat(e.perBeacon()).extracting(PredictionErrors.PerBeacon::t)
                .containsExactly(58.0, -2.0);
        assertThat(e.perBeacon()).extracting(PredictionErrors.PerBeacon::samples)
                .containsExactly(5, 6);
        assertThat(e.perHorizon()).extracting(PredictionErrors.PerHorizon::k)
                .containsExactly(0, 1, 2, 3, 4, 5, 6, 7, 8, 9);
        assertThat(e.perHorizon()).extracting(PredictionErrors.PerHorizon::samples)
                .containsExactly(1, 1, 1, 1, 2, 1, 1, 1, 1, 1);
    }

    @Test
    void aBeaconBetweenSamplesIsComparedWithTheInterpolatedPosition() {
        List<UtmPoint> points = List.of(new UtmPoint(101.0, 0, 30), new UtmPoint(106.0, 0, 30));

        PredictionErrors e = PredictionError.compute(STRAIGHT,
                List.of(new BuiltBeacon(1, 10.1, points)), HOP);

        assertThat(e.perBeacon().get(0).max()).isCloseTo(0, within(1e-9));
    }

    @Test
    void beaconsOfOtherUavsAreSkipped() {
        List<BuiltBeacon> beacons = new ArrayList<>(beacons(1, 0, 5, 0.0));
        beacons.addAll(beacons(2, 0, 5, 50.0));

        PredictionErrors e = PredictionError.compute(STRAIGHT, beacons, HOP);

        assertThat(e.uavId()).isEqualTo(1);
        assertThat(e.perHorizon()).allSatisfy(h -> assertThat(h.max()).isLessThan(1e-9));
    }

    @Test
    void aHoverLooksLikeADriftBecauseRepeatsAreDroppedAsInTheReference() {
        List<TrackPoint> flown = new ArrayList<>();
        for (int i = 0; i <= 80; i++) {
            double t = i * 0.25;
            double x = t < 10 ? 0 : (t - 10) * 4;
            flown.add(new TrackPoint(t, new UtmPoint(x, 0, 30), 0, 0, 0));
        }
        UavTrack hover = new UavTrack(3, "UAV 3", 4, List.of(), flown, List.of());

        PredictionErrors e = PredictionError.compute(hover,
                List.of(new BuiltBeacon(3, 5, List.of(new UtmPoint(0, 0, 30)))), HOP);

        assertThat(e.perBeacon().get(0).max()).isGreaterThan(0).isLessThan(1.0);
    }

    @Test
    void rejectsANonPositiveHop() {
        assertThatThrownBy(() -> PredictionError.compute(STRAIGHT, List.of(), 0))
                .isInstanceOf(IllegalArgumentException.class);
    }

    static UavTrack straight(long id) {
        List<TrackPoint> flown = new ArrayList<>();
        for (int i = 0; i <= END * 4; i++) {
            double t = i * 0.25;
            flown.add(new TrackPoint(t, new UtmPoint(SPEED * t, 0, 30), Math.PI / 2, SPEED, 0));
        }
        return new UavTrack(id, "UAV " + id, SPEED, List.of(), flown, List.of());
    }

    /** Returns one beacon a second from {@code from}, predicting the straight track. */
    static List<BuiltBeacon> beacons(long id, double from, int points, double offset) {
        List<BuiltBeacon> out = new ArrayList<>();
        for (double t = from; t + (points - 1) * HOP <= END; t += 1) {
            out.add(beacon(id, t, points, offset));
        }
        return out;
    }

    static BuiltBeacon beacon(long id, double t, int points, double offset) {
        List<UtmPoint> predicted = new ArrayList<>();
        for (int k = 0; k < points; k++) {
            predicted.add(new UtmPoint(SPEED * (t + k * HOP), offset, 30));
        }
        return new BuiltBeacon(id, t, predicted);
    }
}
