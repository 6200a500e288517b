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
import org.mbcap.sim.radio.NeighbourGrid;

/**
 * Watches ground truth for collisions between UAVs (reference Decision 7): a collision is an
 * event per pair that starts when the pair comes closer than the threshold horizontally (and
 * closer than the vertical threshold) and ends when it separates beyond it again. Soft events
 * use 5 m, hard ones 4 m (paper Table 4). It never stops the run.
 *
 * <p>Events with a UAV that is landing are counted apart: the protocol is off while a UAV lands
 * (paper §4.4), as the reference's detector skips them (reference §7.5).
 *
 * <p>Cost: in a large fleet, pairs are found through the channel's {@link NeighbourGrid}, so
 * a check costs about the UAVs that are close, not the fleet squared. The minimum separation
 * is exact for small fleets and, for large ones, exact among pairs within {@link #NEAR}.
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

    /** Pair distances up to this are tracked for the minimum separation in large fleets [m]. */
    public static final double NEAR = 100.0;
    private static final int EXACT_UP_TO = 64;

    private final long[] ids;
    private final int exactUpTo;
    private final double soft;
    private final double hard;
    private final double vertical;
    private final Map<Long, Open> open = new HashMap<>();
    private final List<Event> closed = new ArrayList<>();
    private final double[] uavMinSeparation;
    private double minSeparation = Double.POSITIVE_INFINITY;
    private final NeighbourGrid grid = new NeighbourGrid(NEAR);
    // The airborne UAVs of a large fleet's check, as the grid indexes them, and scratch.
    private final int[] airborneIndex;
    private final double[] airborneX;
    private final double[] airborneY;
    private final int[] near;
    private final double[] nearDistance;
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
        boolean gridded = ids.length > exactUpTo;
        this.airborneIndex = new int[gridded ? ids.length : 0];
        this.airborneX = new double[airborneIndex.length];
        this.airborneY = new double[airborneIndex.length];
        this.near = new int[airborneIndex.length];
        this.nearDistance = new double[airborneIndex.length];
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
            int m = 0;
            for (int i = 0; i < n; i++) {
                if (airborne[i]) {
                    airborneIndex[m] = i;
                    airborneX[m] = x[i];
                    airborneY[m] = y[i];
                    m++;
                }
            }
            grid.rebuild(airborneX, airborneY, m);
            for (int a = 0; a < m; a++) {
                int found = grid.query(a, near, nearDistance, false);
                for (int k = 0; k < found; k++) {
                    // Each pair once, from the UAV of the lower index.
                    if (near[k] > a) {
                        pair(t, airborneIndex[a], airborneIndex[near[k]], x, y, z, airborne,
                                landing);
                    }
                }
            }
        }
        closeSeparated(t, x, y, z, airborne);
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
}
