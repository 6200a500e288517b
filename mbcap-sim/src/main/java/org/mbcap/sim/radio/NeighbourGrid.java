package org.mbcap.sim.radio;

import java.util.Arrays;

/**
 * Finds the UAVs within a range of a UAV in time proportional to the UAVs nearby, not the
 * fleet: a uniform grid whose cells are at least the range wide, so every neighbour lies in
 * the 3 × 3 cells around the UAV's own. Cells are laid out as one sorted index (counting sort)
 * rebuilt from a snapshot of positions, with the coordinates copied in cell order so that a
 * query reads three contiguous runs of memory (a row of three cells each); nothing is
 * allocated per query.
 *
 * <p>The simulator's one spatial index: the channel finds a sender's receivers with it
 * ({@link NeighbourLists}) and the collision monitor a large fleet's close pairs.
 *
 * <p>The grid holds at most {@code max(4096, 4n)} cells: for a fleet spread far wider than the
 * range, cells grow (by doubling) instead of memory. An infinite range needs no grid: every
 * other UAV is a neighbour.
 */
public final class NeighbourGrid {

    private static final int MIN_CELL_LIMIT = 4096;

    private final double range;
    /** The largest squared distance whose square root is within range: the exact test. */
    private final double inRange2;
    private double[] xs = new double[0];
    private double[] ys = new double[0];
    private int n;
    private double cellSize;
    private double minX;
    private double minY;
    private int width;
    private int height;
    private int[] cellOf = new int[0];
    private int[] cellStart = new int[1];
    private int[] members = new int[0];
    private int[] fillFrom = new int[0];
    private double[] sortedX = new double[0];
    private double[] sortedY = new double[0];

    /** Creates an empty grid for neighbours within {@code range} metres (may be infinite). */
    public NeighbourGrid(double range) {
        if (!(range > 0)) {
            throw new IllegalArgumentException("range must be > 0 m: " + range);
        }
        this.range = range;
        this.inRange2 = Double.isInfinite(range) ? range : largestSquareWithin(range);
    }

    /**
     * Returns the largest t with {@code Math.sqrt(t) <= range}: the square root is monotone
     * and correctly rounded, so {@code d2 <= t} is exactly {@code Math.sqrt(d2) <= range}
     * without taking it.
     */
    static double largestSquareWithin(double range) {
        double t = range * range;
        while (Math.sqrt(t) > range) {
            t = Math.nextDown(t);
        }
        while (Math.sqrt(Math.nextUp(t)) <= range) {
            t = Math.nextUp(t);
        }
        return t;
    }

    /** Indexes the first {@code count} positions; the arrays are read, not kept beyond use. */
    public void rebuild(double[] x, double[] y, int count) {
        this.xs = x;
        this.ys = y;
        this.n = count;
        if (Double.isInfinite(range) || count == 0) {
            return;
        }
        double maxX = Double.NEGATIVE_INFINITY;
        double maxY = Double.NEGATIVE_INFINITY;
        minX = Double.POSITIVE_INFINITY;
        minY = Double.POSITIVE_INFINITY;
        for (int i = 0; i < count; i++) {
            minX = Math.min(minX, x[i]);
            minY = Math.min(minY, y[i]);
            maxX = Math.max(maxX, x[i]);
            maxY = Math.max(maxY, y[i]);
        }
        long limit = Math.max(MIN_CELL_LIMIT, 4L * count);
        cellSize = range;
        while (true) {
            width = (int) Math.min(Integer.MAX_VALUE / 2, (long) ((maxX - minX) / cellSize) + 1);
            height = (int) Math.min(Integer.MAX_VALUE / 2, (long) ((maxY - minY) / cellSize) + 1);
            if ((long) width * height <= limit) {
                break;
            }
            cellSize *= 2;
        }
        int cells = width * height;
        if (cellStart.length < cells + 1) {
            cellStart = new int[cells + 1];
            fillFrom = new int[cells];
        } else {
            Arrays.fill(cellStart, 0, cells + 1, 0);
        }
        if (cellOf.length < count) {
            cellOf = new int[Math.max(count, 2 * cellOf.length)];
            members = new int[cellOf.length];
            sortedX = new double[cellOf.length];
            sortedY = new double[cellOf.length];
        }
        for (int i = 0; i < count; i++) {
            int c = cellY(y[i]) * width + cellX(x[i]);
            cellOf[i] = c;
            cellStart[c + 1]++;
        }
        for (int c = 0; c < cells; c++) {
            cellStart[c + 1] += cellStart[c];
        }
        // Place members back to front so each cell lists its UAVs in index order.
        System.arraycopy(cellStart, 1, fillFrom, 0, cells);
        for (int i = count - 1; i >= 0; i--) {
            members[--fillFrom[cellOf[i]]] = i;
        }
        for (int k = 0; k < count; k++) {
            sortedX[k] = x[members[k]];
            sortedY[k] = y[members[k]];
        }
    }

    /**
     * Writes the indices of the UAVs within the range of UAV {@code i} (itself excluded) and,
     * if {@code withDistances}, their distances [m] into {@code out} and {@code dist}, which
     * must hold {@code n} entries (they serve as scratch too); returns how many. The order is
     * deterministic. Distances are horizontal; with an infinite range they are not computed
     * and read 0. Without them the same UAVs are found, only no square root is taken.
     */
    public int query(int i, int[] out, double[] dist, boolean withDistances) {
        int found = 0;
        if (Double.isInfinite(range)) {
            for (int j = 0; j < n; j++) {
                if (j != i) {
                    out[found] = j;
                    dist[found++] = 0.0;
                }
            }
            return found;
        }
        double x = xs[i];
        double y = ys[i];
        // A generous square test keeps the candidates, without a branch: about a third of the
        // UAVs in the 3 x 3 cells pass it, at random, which a branch mispredicts half the
        // time. Candidates are then confirmed on the distance itself, so "in range" means
        // exactly distance <= range.
        double prefilter = range * range * (1 + 1e-9);
        int cx = cellX(x);
        int cy = cellY(y);
        int fromX = Math.max(0, cx - 1);
        int toX = Math.min(width - 1, cx + 1);
        for (int gy = Math.max(0, cy - 1); gy <= Math.min(height - 1, cy + 1); gy++) {
            // The cells of one row are adjacent in the index: one run covers all three.
            int last = cellStart[gy * width + toX + 1];
            for (int k = cellStart[gy * width + fromX]; k < last; k++) {
                double dx = sortedX[k] - x;
                double dy = sortedY[k] - y;
                double d2 = dx * dx + dy * dy;
                out[found] = k;
                dist[found] = d2;
                found += d2 <= prefilter ? 1 : 0;
            }
        }
        int hits = 0;
        for (int c = 0; c < found; c++) {
            int j = members[out[c]];
            double d2 = dist[c];
            if (j != i && d2 <= inRange2) {
                out[hits] = j;
                if (withDistances) {
                    dist[hits] = Math.sqrt(d2);
                }
                hits++;
            }
        }
        return hits;
    }

    private int cellX(double x) {
        return Math.min(width - 1, (int) ((x - minX) / cellSize));
    }

    private int cellY(double y) {
        return Math.min(height - 1, (int) ((y - minY) / cellSize));
    }
}
