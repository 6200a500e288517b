package org.mbcap.sim.world;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.HashMap;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import java.util.function.Consumer;
import org.mbcap.geo.PlanarGeometry;
import org.mbcap.geo.UtmPoint;

/**
 * Watches ground truth for collisions between UAVs (reference Decision 7): a collision is an
 * event per pair that starts when the pair comes closer than the threshold horizontally (and
 * closer than the vertical threshold) and ends when it separates beyond it again. Soft events
 * use 5 m, hard ones 4 m (paper Table 4). It never stops the run.
 *
 * <p>Events with a UAV that is landing are counted apart: the protocol is off while a UAV lands
 * (paper §4.4), as the reference's detector skips them (reference §7.5).
 *
 * <p>Cost: pairs are found through a uniform grid, so a check costs about the UAVs that are
 * close, not the fleet squared. The minimum separation is exact for small fleets and, for
 * large ones, exact among pairs closer than {@link #NEAR}.
 */
public final class CollisionMonitor {

    /** Severity of a collision event. */
    public enum Severity {
        /** Closer than the soft threshold (5 m). */
        SOFT,
        /** Closer than the hard threshold (4 m). */
        HARD
    }

    /** One collision event; {@code end} is NaN while it lasts. */
    public record Event(long uavA, long uavB, Severity severity, double start, double end,
            double minDistance, double x, double y, boolean involvesLanding) {
    }

    /** Pair distances below this are tracked for the minimum separation in large fleets [m]. */
    public static final double NEAR = 100.0;
    private static final int EXACT_UP_TO = 64;
    private static final int INDEX_BITS = 20;
    private static final long INDEX_MASK = (1L << INDEX_BITS) - 1;
    private static final int CELL_BITS = 22;
    private static final long CELL_MASK = (1L << CELL_BITS) - 1;
    /** Cells of 100 m numbered from -2^21: covers every UTM coordinate. */
    private static final int CELL_OFFSET = 1 << 21;

    private final long[] ids;
    private final int exactUpTo;
    private final double soft;
    private final double hard;
    private final double vertical;
    private final Map<Long, Open> open = new HashMap<>();
    private final List<Event> closed = new ArrayList<>();
    private final double[] uavMinSeparation;
    private double minSeparation = Double.POSITIVE_INFINITY;
    private long[] sorted = new long[0];
    /** The UAVs in the order of the last sort, airborne ones first. */
    private int[] order = new int[0];
    private int[] nextOrder = new int[0];
    // The fleet as place() last put it, for check(t).
    private final double[] placedX;
    private final double[] placedY;
    private final double[] placedZ;
    private final boolean[] placedAirborne;
    private final boolean[] placedLanding;
    private Consumer<Event> onClose = e -> { };

    private static final class Open {
        final int a;
        final int b;
        final double start;
        double min;
        double x;
        double y;
        boolean landing;
        boolean hard;
        double hardStart;
        double hardMin;

        Open(int a, int b, double start) {
            this.a = a;
            this.b = b;
            this.start = start;
            this.min = Double.POSITIVE_INFINITY;
            this.hardMin = Double.POSITIVE_INFINITY;
        }
    }

    /**
     * Creates a monitor of the UAVs {@code ids} with the soft, hard and vertical thresholds [m].
     */
    public CollisionMonitor(long[] ids, double soft, double hard, double vertical) {
        this(ids, soft, hard, vertical, EXACT_UP_TO);
    }

    /** As the public constructor, pairing all UAVs exactly up to {@code exactUpTo} of them. */
    CollisionMonitor(long[] ids, double soft, double hard, double vertical, int exactUpTo) {
        if (!(hard > 0 && soft >= hard && vertical > 0)) {
            throw new IllegalArgumentException("need 0 < hard <= soft and vertical > 0");
        }
        this.ids = ids.clone();
        this.placedX = new double[ids.length];
        this.placedY = new double[ids.length];
        this.placedZ = new double[ids.length];
        this.placedAirborne = new boolean[ids.length];
        this.placedLanding = new boolean[ids.length];
        this.exactUpTo = exactUpTo;
        this.soft = soft;
        this.hard = hard;
        this.vertical = vertical;
        this.uavMinSeparation = new double[ids.length];
        Arrays.fill(uavMinSeparation, Double.POSITIVE_INFINITY);
    }

    /** Makes {@code listener} hear of every event as it ends. */
    public void onClose(Consumer<Event> listener) {
        this.onClose = listener;
    }

    /** Creates a monitor with the paper's thresholds: 5 m soft, 4 m hard, 20 m vertical. */
    public static CollisionMonitor paper(long[] ids) {
        return new CollisionMonitor(ids, 5.0, 4.0, 20.0);
    }

    /**
     * Places UAV {@code i} for the next {@link #check(double)}: at its true position {@code p},
     * counting only if {@code airborne}, and landing if {@code landing}.
     */
    public void place(int i, UtmPoint p, boolean airborne, boolean landing) {
        placedX[i] = p.x();
        placedY[i] = p.y();
        placedZ[i] = p.z();
        placedAirborne[i] = airborne;
        placedLanding[i] = landing;
    }

    /** Checks the fleet at time {@code t} [s] where {@link #place} last put each UAV. */
    public void check(double t) {
        check(t, placedX, placedY, placedZ, placedAirborne, placedLanding);
    }

    /**
     * Checks the fleet at time {@code t} [s]: UAV i is at ({@code x[i]}, {@code y[i]},
     * {@code z[i]}), counts only if {@code airborne[i]}, and is landing if {@code landing[i]}.
     */
    public void check(double t, double[] x, double[] y, double[] z, boolean[] airborne,
            boolean[] landing) {
        int n = ids.length;
        if (n <= exactUpTo) {
            for (int i = 0; i < n; i++) {
                for (int j = i + 1; j < n; j++) {
                    pair(t, i, j, x, y, z, airborne, landing);
                }
            }
        } else {
            int m = sortByCell(x, y, airborne);
            // Where the cells of the column to the right begin, from the one below: these
            // keys only grow from cell to cell in sort order, so one pointer walks forward
            // where a binary search per neighbour cell was 2 % of a 1000-UAV run.
            int right = 0;
            for (int a = 0; a < m; ) {
                long cell = sorted[a] >>> INDEX_BITS;
                int aEnd = runEnd(a, m);
                int cx = (int) (cell >>> CELL_BITS) - CELL_OFFSET;
                int cy = (int) (cell & CELL_MASK) - CELL_OFFSET;
                cellPairs(t, a, aEnd, a, aEnd, true, x, y, z, airborne, landing);
                // The neighbours after this cell in sort order: up (the next key, so the next
                // run if anywhere), and the three to the right.
                if (aEnd < m && (sorted[aEnd] >>> INDEX_BITS) == cellKey(cx, cy + 1)) {
                    cellPairs(t, a, aEnd, aEnd, runEnd(aEnd, m), false, x, y, z, airborne,
                            landing);
                }
                right = from(right, cellKey(cx + 1, cy - 1), m);
                int b = right;
                for (int dy = -1; dy <= 1; dy++) {
                    long key = cellKey(cx + 1, cy + dy);
                    b = from(b, key, m);
                    if (b < m && (sorted[b] >>> INDEX_BITS) == key) {
                        int bEnd = runEnd(b, m);
                        cellPairs(t, a, aEnd, b, bEnd, false, x, y, z, airborne, landing);
                        b = bEnd;
                    }
                }
                a = aEnd;
            }
        }
        closeSeparated(t, x, y, z, airborne);
    }

    /** Returns the first position from {@code i} whose cell key is at least {@code cell}. */
    private int from(int i, long cell, int m) {
        while (i < m && (sorted[i] >>> INDEX_BITS) < cell) {
            i++;
        }
        return i;
    }

    private void cellPairs(double t, int a, int aEnd, int b, int bEnd, boolean same,
            double[] x, double[] y, double[] z, boolean[] airborne, boolean[] landing) {
        for (int p = a; p < aEnd; p++) {
            int i0 = (int) (sorted[p] & INDEX_MASK);
            for (int q = same ? p + 1 : b; q < bEnd; q++) {
                int j0 = (int) (sorted[q] & INDEX_MASK);
                pair(t, Math.min(i0, j0), Math.max(i0, j0), x, y, z, airborne, landing);
            }
        }
    }

    private void pair(double t, int i, int j, double[] x, double[] y, double[] z,
            boolean[] airborne, boolean[] landing) {
        if (!airborne[i] || !airborne[j]) {
            return;
        }
        double d = PlanarGeometry.hypot(x[i] - x[j], y[i] - y[j]);
        if (d < minSeparation) {
            minSeparation = d;
        }
        uavMinSeparation[i] = Math.min(uavMinSeparation[i], d);
        uavMinSeparation[j] = Math.min(uavMinSeparation[j], d);
        if (d >= soft || Math.abs(z[i] - z[j]) >= vertical) {
            return;
        }
        long key = (long) i * ids.length + j;
        Open o = open.get(key);
        if (o == null) {
            o = new Open(i, j, t);
            open.put(key, o);
        }
        if (d < o.min) {
            o.min = d;
            o.x = (x[i] + x[j]) / 2;
            o.y = (y[i] + y[j]) / 2;
        }
        o.landing |= landing[i] || landing[j];
        if (d < hard) {
            if (!o.hard) {
                o.hard = true;
                o.hardStart = t;
                o.hardMin = d;
            }
            o.hardMin = Math.min(o.hardMin, d);
        } else if (o.hard) {
            closeHard(o, t);
        }
    }

    private void closeSeparated(double t, double[] x, double[] y, double[] z,
            boolean[] airborne) {
        Iterator<Open> it = open.values().iterator();
        while (it.hasNext()) {
            Open o = it.next();
            int i = o.a;
            int j = o.b;
            double d = PlanarGeometry.hypot(x[i] - x[j], y[i] - y[j]);
            boolean apart = !airborne[i] || !airborne[j] || d >= soft
                    || Math.abs(z[i] - z[j]) >= vertical;
            if (o.hard && (apart || d >= hard)) {
                closeHard(o, t);
            }
            if (apart) {
                close(new Event(ids[i], ids[j], Severity.SOFT, o.start, t, o.min, o.x, o.y,
                        o.landing));
                it.remove();
            }
        }
    }

    private void closeHard(Open o, double t) {
        close(new Event(ids[o.a], ids[o.b], Severity.HARD, o.hardStart, t, o.hardMin, o.x,
                o.y, o.landing));
        o.hard = false;
    }

    private void close(Event e) {
        closed.add(e);
        onClose.accept(e);
    }

    /** Ends every open event at {@code t}, as at the end of a run. */
    public void finish(double t) {
        for (Open o : open.values()) {
            if (o.hard) {
                closeHard(o, t);
            }
            close(new Event(ids[o.a], ids[o.b], Severity.SOFT, o.start, t, o.min, o.x, o.y,
                    o.landing));
        }
        open.clear();
    }

    /** Returns every event, open ones with end NaN, by start time, then by the UAV ids. */
    public List<Event> events() {
        List<Event> all = new ArrayList<>(closed);
        for (Open o : open.values()) {
            all.add(new Event(ids[o.a], ids[o.b], Severity.SOFT, o.start, Double.NaN, o.min,
                    o.x, o.y, o.landing));
        }
        all.sort(Comparator.comparingDouble(Event::start).thenComparingLong(Event::uavA)
                .thenComparingLong(Event::uavB).thenComparing(Event::severity));
        return all;
    }

    /** Counts the events of {@code severity}, those involving a landing UAV apart or not. */
    public long count(Severity severity, boolean involvingLanding) {
        return events().stream().filter(e -> e.severity() == severity
                && e.involvesLanding() == involvingLanding).count();
    }

    /** Returns the smallest horizontal distance seen between two airborne UAVs [m]. */
    public double minSeparation() {
        return minSeparation;
    }

    /** Returns the smallest distance UAV {@code index} (in the ids array) came to another. */
    public double minSeparationOf(int index) {
        return uavMinSeparation[index];
    }

    /**
     * Sorts the airborne UAVs by grid cell into {@code sorted}, each entry the cell key above
     * the UAV's index; returns how many there are. Sorting primitives costs less than hashing
     * cells. The keys are laid out in the previous check's order, in which a UAV leaves its
     * cell only now and then, and an insertion sort puts the few out of place back (a full
     * sort was 1.5 % of a 1000-UAV run); the order is the unique one of the keys either way.
     */
    private int sortByCell(double[] x, double[] y, boolean[] airborne) {
        int n = ids.length;
        if (sorted.length < n) {
            sorted = new long[n];
            order = new int[n];
            nextOrder = new int[n];
            for (int i = 0; i < n; i++) {
                order[i] = i;
            }
        }
        int m = 0;
        for (int k = 0; k < n; k++) {
            int i = order[k];
            if (airborne[i]) {
                long cell = cellKey((int) Math.floor(x[i] / NEAR), (int) Math.floor(y[i] / NEAR));
                sorted[m++] = (cell << INDEX_BITS) | i;
            }
        }
        if (!insertionSort(sorted, m, 8L * m + 64)) {
            Arrays.sort(sorted, 0, m);
        }
        // The next order: this one's airborne UAVs, then the others as they were.
        int k = m;
        for (int j = 0; j < n; j++) {
            int i = order[j];
            if (!airborne[i]) {
                nextOrder[k++] = i;
            }
        }
        for (int j = 0; j < m; j++) {
            nextOrder[j] = (int) (sorted[j] & INDEX_MASK);
        }
        int[] swap = order;
        order = nextOrder;
        nextOrder = swap;
        return m;
    }

    /**
     * Sorts the first {@code m} keys by insertion, giving up (false, keys partly sorted) once
     * it has moved more than {@code budget}: a shuffled array is left to a real sort.
     */
    static boolean insertionSort(long[] a, int m, long budget) {
        long moved = 0;
        for (int i = 1; i < m; i++) {
            long key = a[i];
            int j = i - 1;
            while (j >= 0 && a[j] > key) {
                a[j + 1] = a[j];
                j--;
            }
            a[j + 1] = key;
            moved += i - 1 - j;
            if (moved > budget) {
                return false;
            }
        }
        return true;
    }

    private int runEnd(int from, int m) {
        long cell = sorted[from] >>> INDEX_BITS;
        int i = from + 1;
        while (i < m && (sorted[i] >>> INDEX_BITS) == cell) {
            i++;
        }
        return i;
    }

    /** Packs cell (cx, cy) into 44 bits, ordered by cx then cy. */
    private static long cellKey(int cx, int cy) {
        return ((long) (cx + CELL_OFFSET) << CELL_BITS) | ((cy + CELL_OFFSET) & CELL_MASK);
    }
}
