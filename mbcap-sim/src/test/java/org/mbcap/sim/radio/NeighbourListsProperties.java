package org.mbcap.sim.radio;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Arrays;
import java.util.SplittableRandom;
import java.util.stream.IntStream;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.IntRange;

/**
 * The lists answer every query as a grid over the latest positions does: the same UAVs, with
 * the same distances, in index order, while the fleet moves, now and then by more than the
 * skin at once, and grows.
 */
class NeighbourListsProperties {

    @Property(tries = 200)
    void listsAnswerAsTheGridOverTheLatestPositions(
            @ForAll @IntRange(min = 1, max = 200) int n,
            @ForAll @DoubleRange(min = 10, max = 20_000) double spread,
            @ForAll @DoubleRange(min = 1, max = 1499) double range,
            @ForAll @DoubleRange(min = 0.5, max = 200) double skin,
            @ForAll long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        int capacity = n + 20;
        double[] xs = new double[capacity];
        double[] ys = new double[capacity];
        int count = n;
        for (int i = 0; i < capacity; i++) {
            boolean stacked = i > 0 && random.nextInt(10) == 0;
            xs[i] = stacked ? xs[i - 1] : 500_000 + random.nextDouble(spread);
            ys[i] = stacked ? ys[i - 1] : 4_000_000 + random.nextDouble(spread);
        }
        NeighbourLists lists = new NeighbourLists(range, skin);
        NeighbourGrid grid = new NeighbourGrid(range);
        int[] out = new int[capacity];
        double[] dist = new double[capacity];
        int[] expected = new int[capacity];
        double[] expectedDist = new double[capacity];
        for (int step = 0; step < 30; step++) {
            if (step > 0) {
                double move = random.nextInt(8) == 0 ? skin : skin / 10;
                for (int i = 0; i < count; i++) {
                    xs[i] += random.nextDouble(-move, move);
                    ys[i] += random.nextDouble(-move, move);
                }
                if (random.nextInt(10) == 0 && count < capacity) {
                    count++;  // a UAV attaches to the channel
                }
            }
            lists.rebuild(xs, ys, count);
            grid.rebuild(xs, ys, count);
            // Ask about some UAVs only, as frames do: the others' lists go stale unasked.
            for (int i = 0; i < count; i++) {
                if (random.nextInt(3) == 0) {
                    continue;
                }
                boolean withDistances = random.nextBoolean();
                int want = grid.query(i, expected, expectedDist, withDistances);
                long[] byIndex = new long[want];
                for (int k = 0; k < want; k++) {
                    byIndex[k] = (long) expected[k] << 32 | k;
                }
                Arrays.sort(byIndex);
                int got = lists.query(i, out, dist, withDistances);
                assertThat(got).as("neighbours of %d at step %d", i, step).isEqualTo(want);
                for (int k = 0; k < want; k++) {
                    int from = (int) byIndex[k];
                    assertThat(out[k]).isEqualTo(expected[from]);
                    if (withDistances) {
                        assertThat(dist[k]).isEqualTo(expectedDist[from]);
                    }
                }
            }
        }
    }

    @Property(tries = 50)
    void anUnlimitedRangeListsEveryOtherUav(@ForAll @IntRange(min = 1, max = 50) int n) {
        NeighbourLists lists = new NeighbourLists(Double.POSITIVE_INFINITY);
        double[] zeros = new double[n];
        lists.rebuild(zeros, zeros, n);
        int[] out = new int[n];
        for (int i = 0; i < n; i++) {
            int found = lists.query(i, out, new double[n], false);
            int finalI = i;
            assertThat(Arrays.copyOf(out, found))
                    .isEqualTo(IntStream.range(0, n).filter(j -> j != finalI).toArray());
        }
    }
}
