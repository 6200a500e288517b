package org.mbcap.sim.fleet;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.mbcap.geo.PlanarGeometry;
import org.mbcap.geo.UtmPoint;
import org.mbcap.sim.engine.RandomStreams;
import org.mbcap.sim.scenario.RandomFleetSpec;

/** Paper §5.4.1, Algorithms 1-2. */
class RandomFleetTest {

    private static final UtmPoint CENTRE = new UtmPoint(725_000, 4_372_000, 0);

    private static List<RandomFleet.Route> fleet(int n, long seed) {
        return RandomFleet.generate(RandomFleetSpec.paper(n), CENTRE,
                new RandomStreams(seed).stream("fleet"));
    }

    @ParameterizedTest(name = "{0} UAVs")
    @ValueSource(ints = {25, 100, 1000})
    void startsLieInTheAreaAtLeast100MetresApart(int n) {
        List<RandomFleet.Route> routes = fleet(n, 7);
        assertThat(routes).hasSize(n);
        for (int i = 0; i < n; i++) {
            UtmPoint a = routes.get(i).start();
            assertThat(Math.abs(a.x() - CENTRE.x())).isLessThanOrEqualTo(2500);
            assertThat(Math.abs(a.y() - CENTRE.y())).isLessThanOrEqualTo(2500);
            for (int j = i + 1; j < n; j++) {
                assertThat(a.distance2d(routes.get(j).start())).isGreaterThanOrEqualTo(100);
            }
        }
    }

    @Test
    void missionsHaveTheirSegmentsInRangeAndStayInTheArea() {
        for (RandomFleet.Route r : fleet(25, 3)) {
            List<UtmPoint> w = r.waypoints();
            assertThat(w).hasSize(100);
            assertThat(w.get(0)).isEqualTo(r.start());
            for (int k = 1; k < w.size(); k++) {
                assertThat(w.get(k - 1).distance2d(w.get(k))).isBetween(250.0, 500.0);
                assertThat(Math.abs(w.get(k).x() - CENTRE.x())).isLessThanOrEqualTo(2500);
                assertThat(Math.abs(w.get(k).y() - CENTRE.y())).isLessThanOrEqualTo(2500);
                assertThat(w.get(k).z()).isEqualTo(30);
            }
        }
    }

    @Test
    void withAlpha075MostTurnsStayWithinTheGaussMarkovCone() {
        int inCone = 0;
        int turns = 0;
        for (RandomFleet.Route r : fleet(50, 11)) {
            List<UtmPoint> w = r.waypoints();
            for (int k = 2; k < w.size(); k++) {
                double turn = Math.abs(PlanarGeometry.signedTurn(w.get(k - 2), w.get(k - 1),
                        w.get(k)));
                turns++;
                // gamma = 2 pi (1 - 0.75) = pi / 2: at most pi / 4 either way, unless bouncing.
                if (turn <= Math.PI / 4 + 1e-9) {
                    inCone++;
                }
            }
        }
        assertThat((double) inCone / turns).isGreaterThan(0.8);
    }

    @Test
    void theSameSeedGivesTheSameFleetAndAnotherSeedAnother() {
        assertThat(fleet(25, 42)).isEqualTo(fleet(25, 42));
        assertThat(fleet(25, 42)).isNotEqualTo(fleet(25, 43));
    }

    @Test
    void rejectsAFleetThatCannotFitItsMinimumDistance() {
        assertThatThrownBy(() -> new RandomFleetSpec(10_000, 5000, 100, 250, 500, 0.75, 100, 30,
                10)).hasMessageContaining("minDistance");
    }
}
