package org.mbcap.uav.mavlink;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.OptionalDouble;
import org.mbcap.runtime.Clock;

/**
 * Vehicle time as the autopilots keep it: a clock that runs at the rate their own clocks
 * (time_boot_ms of SYSTEM_TIME) are seen to run against the wall, not at an assumed rate.
 *
 * <p>Why: a SITL asked for {@code --speedup 5} on a busy machine may reach only 3.2x (issue
 * 17: every recorded time was then wrong by that ratio). This clock starts at the rate it is
 * told to expect and, once an autopilot's clock has been watched for {@link #MIN_SPAN_NANOS}
 * of wall time, runs at the rate measured over the last {@link #WINDOW_NANOS} (the mean of
 * every autopilot's, when a run drives several). A real flight controller keeps real time,
 * so on a Raspberry Pi it runs at 1 to within the link's jitter.
 *
 * <p>Only the rate follows the autopilots, not their readings: the clock never jumps and
 * never runs backwards, also when an autopilot reboots (its time_boot_ms starts again; that
 * autopilot's watch starts again too). Thread-safe.
 */
public final class AutopilotClock implements Clock {

    /** The wall time over which the rate is measured [ns]. */
    public static final long WINDOW_NANOS = 10_000_000_000L;
    /** The shortest watch whose rate is used [ns of wall time]. */
    public static final long MIN_SPAN_NANOS = 2_000_000_000L;
    /** A time_boot_ms this far behind the last one is a reboot [ms]. */
    static final long REBOOT_STEP_MILLIS = 2000;

    private final Clock wall;
    private final double nominal;
    private final Map<Object, Watch> watches = new LinkedHashMap<>();
    private long anchorWall;
    private long anchorValue;
    private double rate;
    private long last;

    /**
     * Starts a clock reading 0 now.
     *
     * @param wall the wall clock it measures against
     * @param nominalRate the rate to run at until an autopilot has been watched long enough
     *     (the {@code --speedup} asked for; 1 for a real flight controller)
     */
    public AutopilotClock(Clock wall, double nominalRate) {
        if (!(nominalRate > 0 && nominalRate <= 100)) {
            throw new IllegalArgumentException("the nominal rate must be in (0, 100]: "
                    + nominalRate);
        }
        this.wall = wall;
        this.nominal = nominalRate;
        this.rate = nominalRate;
        this.anchorWall = wall.nanoTime();
    }

    @Override
    public synchronized long nanoTime() {
        long v = anchorValue + Math.round((wall.nanoTime() - anchorWall) * rate);
        last = Math.max(last, v);
        return last;
    }

    @Override
    public long wallNanos(long nanos) {
        double r;
        synchronized (this) {
            r = rate;
        }
        return (long) Math.ceil(nanos / r);
    }

    /** Returns the rate it runs at now: vehicle seconds per wall second. */
    public synchronized double rate() {
        return rate;
    }

    /** Returns the rate it was told to expect. */
    public double nominalRate() {
        return nominal;
    }

    /**
     * Takes a reading of {@code source}'s clock: its time_boot_ms is {@code bootMillis} now.
     *
     * @return true if the reading is far behind the last one (the autopilot rebooted)
     */
    public boolean onAutopilotTime(Object source, long bootMillis) {
        synchronized (this) {
            long now = wall.nanoTime();
            Watch w = watches.computeIfAbsent(source, s -> new Watch());
            boolean rebooted = w.add(now, bootMillis);
            double measured = windowRate();
            if (!Double.isNaN(measured) && measured != rate) {
                anchorValue = nanoTime();
                anchorWall = now;
                rate = measured;
            }
            return rebooted;
        }
    }

    /**
     * Returns each autopilot's rate over all it was watched (vehicle seconds per wall second),
     * in the order they were first heard; an autopilot watched too briefly is left out.
     */
    public synchronized Map<Object, Double> measuredRates() {
        Map<Object, Double> out = new LinkedHashMap<>();
        for (Map.Entry<Object, Watch> e : watches.entrySet()) {
            if (e.getValue().totalWall >= MIN_SPAN_NANOS) {
                out.put(e.getKey(), e.getValue().totalRate());
            }
        }
        return out;
    }

    /** Returns the mean of {@link #measuredRates()}, empty before any autopilot was watched. */
    public synchronized OptionalDouble measuredRate() {
        return measuredRates().values().stream().mapToDouble(Double::doubleValue).average();
    }

    private double windowRate() {
        double sum = 0;
        int n = 0;
        for (Watch w : watches.values()) {
            double r = w.windowRate();
            if (!Double.isNaN(r)) {
                sum += r;
                n++;
            }
        }
        // A stalled autopilot (rate 0) must not stop the clock that times its link loss.
        return n == 0 ? Double.NaN : Math.max(sum / n, nominal / 20);
    }

    /** One autopilot's readings: the last window of them, and totals since first heard. */
    private static final class Watch {
        private final Deque<long[]> window = new ArrayDeque<>();
        private long lastBoot = Long.MIN_VALUE;
        private long lastWall;
        private long totalBootMillis;
        private long totalWall;

        boolean add(long wallNow, long bootMillis) {
            boolean rebooted = lastBoot != Long.MIN_VALUE
                    && bootMillis < lastBoot - REBOOT_STEP_MILLIS;
            if (rebooted) {
                window.clear();
            } else if (lastBoot != Long.MIN_VALUE && bootMillis >= lastBoot) {
                totalBootMillis += bootMillis - lastBoot;
                totalWall += wallNow - lastWall;
            }
            if (lastBoot == Long.MIN_VALUE || rebooted || bootMillis >= lastBoot) {
                lastBoot = bootMillis;
                lastWall = wallNow;
                window.addLast(new long[] {wallNow, bootMillis});
            }
            while (window.size() > 2 && wallNow - window.peekFirst()[0] > WINDOW_NANOS) {
                window.removeFirst();
            }
            return rebooted;
        }

        double windowRate() {
            if (window.size() < 2) {
                return Double.NaN;
            }
            long[] first = window.peekFirst();
            long[] lastSample = window.peekLast();
            long span = lastSample[0] - first[0];
            if (span < MIN_SPAN_NANOS) {
                return Double.NaN;
            }
            return (lastSample[1] - first[1]) * 1e6 / span;
        }

        double totalRate() {
            return totalBootMillis * 1e6 / totalWall;
        }
    }
}
