package org.mbcap.sim.radio;

import java.util.Arrays;

/**
 * Finds the UAVs within a range of a UAV at the latest positions, in index order, testing
 * about 80 UAVs in a 1000-UAV fleet where a {@link NeighbourGrid} search tests the 200 or so in
 * the 3 × 3 cells around: Verlet lists. Each UAV keeps the UAVs within {@code range + skin} of
 * it at the start of a list epoch, found through a grid over those positions. While no UAV has
 * moved more than half the skin since, every UAV within range now is on the list (the triangle
 * inequality), so a query tests the list only. A new epoch starts once some UAV has moved
 * further; lists are rebuilt as they are next asked for.
 *
 * <p>Carrier sense breaks ties between frames in the order their receivers come, so that
 * order is part of a run's outcome: here it is the UAVs' index order, which does not depend on
 * where cell edges happen to fall.
 */
final class NeighbourLists {

    /** Sized so that lists last about 3 s at the top planned speed, 15 m/s [m]. */
    static final double DEFAULT_SKIN = 100;
    /** Rounding in the displacement test: far below a move that matters [m]. */
    private static final double SLACK = 1e-3;

    private final double skin;
    /** The positions at the start of the list epoch, searched for {@code range + skin}. */
    private final NeighbourGrid wide;
    /** Every other UAV, for an infinite range. */
    private final NeighbourGrid unlimited;
    private final double inRange2;
    private double[] xs = new double[0];
    private double[] ys = new double[0];
    private double[] x0 = new double[0];
    private double[] y0 = new double[0];
    private int n = -1;
    private long epoch;
    private long[] builtIn = new long[0];
    private int[][] lists = new int[0][];
    private int[] sizes = new int[0];
    private int[] wideOut = new int[0];
    private double[] wideDist = new double[0];
    /** Scratch: one bit per UAV, all clear between builds. */
    private long[] members = new long[0];

    /** Creates empty lists for neighbours within {@code range} metres (may be infinite). */
    NeighbourLists(double range) {
        this(range, DEFAULT_SKIN);
    }

    /** As {@link #NeighbourLists(double)}, with lists {@code skin} metres wider than range. */
    NeighbourLists(double range, double skin) {
        if (!(range > 0)) {
            throw new IllegalArgumentException("range must be > 0 m: " + range);
        }
        if (!(skin > 0)) {
            throw new IllegalArgumentException("skin must be > 0 m: " + skin);
        }
        this.skin = skin;
        boolean infinite = Double.isInfinite(range);
        this.wide = infinite ? null : new NeighbourGrid(range + skin);
        this.unlimited = infinite ? new NeighbourGrid(range) : null;
        this.inRange2 = infinite ? range : NeighbourGrid.largestSquareWithin(range);
    }

    /** Takes the first {@code count} positions as the latest; the arrays are read in place. */
    void rebuild(double[] x, double[] y, int count) {
        xs = x;
        ys = y;
        if (unlimited != null) {
            unlimited.rebuild(x, y, count);
        } else if (count != n || movedTooFar(count)) {
            startEpoch(count);
        }
    }

    /** Tells whether some UAV moved more than half the skin since the epoch began. */
    private boolean movedTooFar(int count) {
        double most = 0;
        for (int i = 0; i < count; i++) {
            double dx = xs[i] - x0[i];
            double dy = ys[i] - y0[i];
            most = Math.max(most, dx * dx + dy * dy);
        }
        // Written so that a NaN position, which makes every list suspect, reads as too far.
        return !(2 * Math.sqrt(most) + SLACK <= skin);
    }

    private void startEpoch(int count) {
        if (x0.length < count) {
            int size = Math.max(count, 2 * x0.length);
            x0 = new double[size];
            y0 = new double[size];
            builtIn = new long[size];
            lists = Arrays.copyOf(lists, size);
            sizes = new int[size];
            wideOut = new int[size];
            wideDist = new double[size];
            members = new long[(size + 63) >>> 6];
        }
        System.arraycopy(xs, 0, x0, 0, count);
        System.arraycopy(ys, 0, y0, 0, count);
        wide.rebuild(x0, y0, count);
        n = count;
        epoch++;
    }

    /**
     * Writes the indices of the UAVs within range of UAV {@code i} at the latest positions
     * (itself excluded), in increasing order, and, if {@code withDistances}, their horizontal
     * distances [m] into {@code out} and {@code dist}, which must hold {@code n}; returns how
     * many. "Within range" means {@code Math.sqrt(d2) <= range}, as in {@link NeighbourGrid}.
     * With an infinite range distances are not computed and read 0.
     */
    int query(int i, int[] out, double[] dist, boolean withDistances) {
        if (unlimited != null) {
            return unlimited.query(i, out, dist, withDistances);
        }
        if (builtIn[i] != epoch) {
            build(i);
        }
        int[] list = lists[i];
        int size = sizes[i];
        double[] x = xs;
        double[] y = ys;
        double xi = x[i];
        double yi = y[i];
        int hits = 0;
        // Branch-free: about four in five of a list are in range, at random.
        for (int k = 0; k < size; k++) {
            int j = list[k];
            double dx = x[j] - xi;
            double dy = y[j] - yi;
            double d2 = dx * dx + dy * dy;
            out[hits] = j;
            dist[hits] = d2;
            hits += d2 <= inRange2 ? 1 : 0;
        }
        if (withDistances) {
            for (int k = 0; k < hits; k++) {
                dist[k] = Math.sqrt(dist[k]);
            }
        }
        return hits;
    }

    /** Lists the UAVs within {@code range + skin} of UAV {@code i} at the epoch's start. */
    private void build(int i) {
        int found = wide.query(i, wideOut, wideDist, false);
        if (lists[i] == null || lists[i].length < found) {
            lists[i] = new int[Math.max(found, 16) + found / 2];
        }
        // Into index order through a bit per UAV: the grid lists them cell by cell, and a
        // sort of each list was 1 % of a 1000-UAV run.
        long[] bits = members;
        for (int k = 0; k < found; k++) {
            bits[wideOut[k] >>> 6] |= 1L << wideOut[k];
        }
        int[] list = lists[i];
        int size = 0;
        for (int w = 0; size < found; w++) {
            long word = bits[w];
            bits[w] = 0;
            while (word != 0) {
                list[size++] = w << 6 | Long.numberOfTrailingZeros(word);
                word &= word - 1;
            }
        }
        sizes[i] = found;
        builtIn[i] = epoch;
    }
}
