package org.mbcap.sim.radio;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.IntRange;

/** The grid finds exactly the neighbours a brute-force scan finds, in any fleet layout. */
class NeighbourGridProperties {

    @Property(tries = 300)
    void gridFindsExactlyTheUavsWithinRange(
            @ForAll @IntRange(min = 1, max = 300) int n,
            @ForAll @DoubleRange(min = 1, max = 100_000) double spread,
            @ForAll @DoubleRange(min = 1, max = 1499) double range,
            @ForAll long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        double[] xs = new double[n];
        double[] ys = new double[n];
        for (int i = 0; i < n; i++) {
            // Some UAVs share a spot: the grid must cope with zero extent and ties.
            boolean stacked = i > 0 && random.nextInt(10) == 0;
            xs[i] = stacked ? xs[i - 1] : 500_000 + random.nextDouble(spread);
            ys[i] = stacked ? ys[i - 1] : 4_000_000 + random.nextDouble(spread);
        }
        NeighbourGrid grid = new NeighbourGrid(range);
        // A grid is rebuilt every position refresh: an earlier, different layout must not leak.
        double[] far = new double[n];
        for (int i = 0; i < n; i++) {
            far[i] = 3 * xs[i];
        }
        grid.rebuild(far, ys, n);
        grid.rebuild(xs, ys, n);
        int[] out = new int[n];
        double[] dist = new double[n];
        int[] bare = new int[n];
        for (int i = 0; i < n; i++) {
            int found = grid.query(i, out, dist, true);
            List<Integer> got = new ArrayList<>();
            for (int k = 0; k < found; k++) {
                got.add(out[k]);
                assertThat(dist[k]).isEqualTo(Math.sqrt(sq(xs[out[k]] - xs[i])
                        + sq(ys[out[k]] - ys[i])));
            }
            assertThat(got).containsExactlyInAnyOrderElementsOf(bruteForce(i, xs, ys, range));
            // Without distances: the same UAVs in the same order.
            assertThat(grid.query(i, bare, new double[n], false)).isEqualTo(found);
            assertThat(Arrays.copyOf(bare, found)).isEqualTo(Arrays.copyOf(out, found));
        }
    }

    /** UAVs a few ulps either side of the range: the test without a root agrees with it. */
    @Property(tries = 300)
    void theEdgeOfTheRangeIsDecidedAsTheSquareRootDecidesIt(
            @ForAll @DoubleRange(min = 1, max = 1499) double range,
            @ForAll @IntRange(min = -4, max = 4) int ulps,
            @ForAll @DoubleRange(min = 0, max = 1) double turn) {
        double d = range;
        for (int k = 0; k < Math.abs(ulps); k++) {
            d = ulps > 0 ? Math.nextUp(d) : Math.nextDown(d);
        }
        double[] xs = {500_000, 500_000 + d * Math.cos(turn)};
        double[] ys = {4_000_000, 4_000_000 + d * Math.sin(turn)};
        NeighbourGrid grid = new NeighbourGrid(range);
        grid.rebuild(xs, ys, 2);
        boolean within = !bruteForce(0, xs, ys, range).isEmpty();
        assertThat(grid.query(0, new int[2], new double[2], false)).isEqualTo(within ? 1 : 0);
        assertThat(grid.query(0, new int[2], new double[2], true)).isEqualTo(within ? 1 : 0);
    }

    /** Every squared distance near the range's square is in range exactly when its root is. */
    @Property(tries = 500)
    void theSquaredTestAgreesWithTheRootOnEveryDoubleNearTheEdge(
            @ForAll @DoubleRange(min = 1, max = 100_000) double range) {
        double limit = NeighbourGrid.largestSquareWithin(range);
        double t = range * range;
        for (int k = 0; k < 16; k++) {
            t = Math.nextDown(t);
        }
        for (int k = 0; k < 32; k++, t = Math.nextUp(t)) {
            assertThat(t <= limit).as("%s^2 against %s", range, t)
                    .isEqualTo(Math.sqrt(t) <= range);
        }
    }

    @Property(tries = 50)
    void anInfiniteRangeMakesEveryOtherUavANeighbour(@ForAll @IntRange(min = 1, max = 50) int n) {
        NeighbourGrid grid = new NeighbourGrid(Double.POSITIVE_INFINITY);
        grid.rebuild(new double[n], new double[n], n);
        int[] out = new int[n];
        assertThat(grid.query(0, out, new double[n], true)).isEqualTo(n - 1);
        for (int k = 0; k < n - 1; k++) {
            assertThat(out[k]).isEqualTo(k + 1);
        }
    }

    private static List<Integer> bruteForce(int i, double[] xs, double[] ys, double range) {
        List<Integer> within = new ArrayList<>();
        for (int j = 0; j < xs.length; j++) {
            if (j != i && Math.sqrt(sq(xs[j] - xs[i]) + sq(ys[j] - ys[i])) <= range) {
                within.add(j);
            }
        }
        return within;
    }

    private static double sq(double v) {
        return v * v;
    }
}
