package org.mbcap.sim.world;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.random.RandomGenerator;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.mbcap.geo.UtmPoint;
import org.mbcap.sim.engine.RandomStreams;

/** The grid finds the same collisions as pairing every UAV with every other. */
class CollisionMonitorProperties {

    @Property(tries = 60)
    void theGridAgreesWithTheExactScan(@ForAll @IntRange(min = 2, max = 150) int n,
            @ForAll long seed) {
        long[] ids = new long[n];
        for (int i = 0; i < n; i++) {
            ids[i] = 10 + i;
        }
        CollisionMonitor grid = new CollisionMonitor(ids, 5, 4, 20, 0);
        CollisionMonitor exact = new CollisionMonitor(ids, 5, 4, 20, Integer.MAX_VALUE);
        // Fed one UAV at a time, as the engines do.
        CollisionMonitor placed = new CollisionMonitor(ids, 5, 4, 20, 0);
        RandomGenerator rng = new RandomStreams(seed).stream("monitor");
        double[] x = new double[n];
        double[] y = new double[n];
        double[] z = new double[n];
        boolean[] air = new boolean[n];
        boolean[] landing = new boolean[n];
        // Crowded: a 300 m square around a UTM point, with cell edges every 100 m inside.
        for (int step = 0; step < 20; step++) {
            for (int i = 0; i < n; i++) {
                if (step == 0) {
                    x[i] = 725_000 + rng.nextDouble() * 300;
                    y[i] = 4_372_000 + rng.nextDouble() * 300;
                } else {
                    x[i] += rng.nextDouble(-8, 8);
                    y[i] += rng.nextDouble(-8, 8);
                }
                z[i] = 30 + rng.nextDouble(-15, 15);
                air[i] = rng.nextDouble() < 0.95;
                landing[i] = rng.nextDouble() < 0.05;
            }
            grid.check(step, x, y, z, air, landing);
            exact.check(step, x, y, z, air, landing);
            for (int i = 0; i < n; i++) {
                placed.place(i, new UtmPoint(x[i], y[i], z[i]), air[i], landing[i]);
            }
            placed.check(step);
        }
        assertThat(grid.events()).isEqualTo(exact.events());
        assertThat(placed.events()).isEqualTo(exact.events());
        assertThat(placed.minSeparation()).isEqualTo(grid.minSeparation());
        if (exact.minSeparation() < CollisionMonitor.NEAR) {
            assertThat(grid.minSeparation()).isEqualTo(exact.minSeparation());
        }
    }
}
