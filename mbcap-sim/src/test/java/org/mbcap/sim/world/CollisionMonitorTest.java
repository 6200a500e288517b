package org.mbcap.sim.world;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Arrays;
import org.junit.jupiter.api.Test;

/** Reference Decision 7: collisions as events per pair, soft below 5 m, hard below 4 m. */
class CollisionMonitorTest {

    private static final boolean[] BOTH = {true, true};
    private static final boolean[] NONE = {false, false};

    /** Two UAVs on the x axis, {@code d} metres apart, at altitudes za and zb. */
    private static void at(CollisionMonitor m, double t, double d, double za, double zb,
            boolean[] landing) {
        m.check(t, new double[] {0, d}, new double[] {0, 0}, new double[] {za, zb}, BOTH,
                landing);
    }

    @Test
    void aPassAtThreeMetresIsOneSoftAndOneHardEvent() {
        CollisionMonitor m = CollisionMonitor.paper(new long[] {1, 2});
        double[] distances = {10, 6, 4.5, 3.5, 3, 3.5, 4.5, 6, 10};
        for (int k = 0; k < distances.length; k++) {
            at(m, k, distances[k], 30, 30, NONE);
        }
        assertThat(m.count(CollisionMonitor.Severity.SOFT, false)).isEqualTo(1);
        assertThat(m.count(CollisionMonitor.Severity.HARD, false)).isEqualTo(1);
        CollisionMonitor.Event soft = m.events().stream()
                .filter(e -> e.severity() == CollisionMonitor.Severity.SOFT).findFirst()
                .orElseThrow();
        assertThat(soft.start()).isEqualTo(2);
        assertThat(soft.end()).isEqualTo(7);
        assertThat(soft.minDistance()).isEqualTo(3);
        assertThat(m.minSeparation()).isEqualTo(3);
    }

    @Test
    void approachingTwiceIsTwoEventsWhileStayingCloseIsOne() {
        CollisionMonitor m = CollisionMonitor.paper(new long[] {1, 2});
        double[] distances = {4.9, 4.9, 4.9, 6, 4.8, 4.8, 7};
        for (int k = 0; k < distances.length; k++) {
            at(m, k, distances[k], 30, 30, NONE);
        }
        assertThat(m.count(CollisionMonitor.Severity.SOFT, false)).isEqualTo(2);
        assertThat(m.count(CollisionMonitor.Severity.HARD, false)).isZero();
    }

    @Test
    void uavsFarApartVerticallyDoNotCollide() {
        CollisionMonitor m = CollisionMonitor.paper(new long[] {1, 2});
        at(m, 0, 1, 30, 51, NONE);
        at(m, 1, 10, 30, 51, NONE);
        assertThat(m.events()).isEmpty();
        assertThat(m.minSeparation()).isEqualTo(1);  // horizontal, as the paper measures
    }

    @Test
    void eventsWithALandingUavAreCountedApart() {
        CollisionMonitor m = CollisionMonitor.paper(new long[] {1, 2});
        at(m, 0, 3, 30, 25, new boolean[] {false, true});
        at(m, 1, 8, 30, 20, NONE);
        assertThat(m.count(CollisionMonitor.Severity.SOFT, false)).isZero();
        assertThat(m.count(CollisionMonitor.Severity.SOFT, true)).isEqualTo(1);
    }

    @Test
    void aUavOnTheGroundCollidesWithNothing() {
        CollisionMonitor m = CollisionMonitor.paper(new long[] {1, 2});
        m.check(0, new double[] {0, 1}, new double[] {0, 0}, new double[] {0, 0},
                new boolean[] {true, false}, NONE);
        assertThat(m.events()).isEmpty();
        assertThat(m.minSeparation()).isInfinite();
    }

    @Test
    void anOpenEventIsClosedByFinish() {
        CollisionMonitor m = CollisionMonitor.paper(new long[] {1, 2});
        at(m, 0, 2, 30, 30, NONE);
        assertThat(m.events()).allSatisfy(e -> assertThat(e.end()).isNaN());
        m.finish(5);
        assertThat(m.events()).hasSize(2).allSatisfy(e -> assertThat(e.end()).isEqualTo(5));
    }

    @Test
    void aLargeFleetFindsCloseNeighboursAcrossGridCells() {
        int n = 500;
        long[] ids = new long[n];
        double[] x = new double[n];
        double[] y = new double[n];
        double[] z = new double[n];
        boolean[] air = new boolean[n];
        for (int i = 0; i < n; i++) {
            ids[i] = 1000 + i;
            x[i] = (i % 25) * 200.0;
            y[i] = (i / 25) * 200.0;
            z[i] = 30;
            air[i] = true;
        }
        // UAVs 0 and 1 meet 2 m apart on both sides of the x = 100 m cell edge.
        x[0] = 99;
        x[1] = 101;
        boolean[] landing = new boolean[n];
        CollisionMonitor m = CollisionMonitor.paper(ids);
        m.check(0, x, y, z, air, landing);
        assertThat(m.minSeparation()).isCloseTo(2, within(1e-9));
        assertThat(m.count(CollisionMonitor.Severity.HARD, false)).isZero();  // still open
        assertThat(m.events()).extracting(CollisionMonitor.Event::uavA).containsOnly(1000L);
        x[1] = 300;
        m.check(1, x, y, z, air, landing);
        assertThat(m.count(CollisionMonitor.Severity.SOFT, false)).isEqualTo(1);
        assertThat(m.count(CollisionMonitor.Severity.HARD, false)).isEqualTo(1);
        // Large fleets track separations below NEAR (100 m) only.
        assertThat(m.minSeparationOf(3)).isInfinite();
        assertThat(m.minSeparationOf(2)).isEqualTo(100);  // UAV 1 moved to 100 m from it
        assertThat(Arrays.stream(ids).count()).isEqualTo(n);
    }
}
