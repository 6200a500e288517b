package org.mbcap.runtime;

/**
 * The gaps between successive events of one stream (beacons sent, or heard from one
 * neighbour) in a fixed table: {@link #BIN_NANOS} wide bins up to {@link #RANGE_NANOS}, and the
 * longest gap exactly. Constant memory whatever the traffic, so a deployment can keep one per
 * neighbour and log how regular its beacons were (issue 23: the period must stay 200 ms under a
 * flood). One writer; readers get a consistent-enough view for a log line.
 */
public final class GapHistogram {

    /** Width of a bin [ns]. */
    public static final long BIN_NANOS = 5_000_000L;
    /** Gaps up to this are binned; longer ones count in the last bin [ns]. */
    public static final long RANGE_NANOS = 2_000_000_000L;

    private final long[] bins = new long[(int) (RANGE_NANOS / BIN_NANOS) + 1];
    private long last = Long.MIN_VALUE;
    private volatile long count;
    private volatile long max;

    /** Records an event at {@code nowNanos}; the first only starts the clock. */
    public synchronized void event(long nowNanos) {
        if (last != Long.MIN_VALUE) {
            long gap = Math.max(0, nowNanos - last);
            bins[(int) Math.min(bins.length - 1, gap / BIN_NANOS)]++;
            count++;
            if (gap > max) {
                max = gap;
            }
        }
        last = nowNanos;
    }

    /** Returns how many gaps were recorded. */
    public long gaps() {
        return count;
    }

    /** Returns the longest gap [ns], 0 before two events. */
    public long maxNanos() {
        return max;
    }

    /**
     * Returns the {@code q} quantile (0..1) of the gaps [ns]: the upper edge of the bin it
     * falls in (so within {@link #BIN_NANOS} above the truth), at most the longest gap; 0
     * before two events.
     */
    public synchronized long quantileNanos(double q) {
        if (count == 0) {
            return 0;
        }
        long rank = (long) Math.ceil(q * count);
        long seen = 0;
        for (int i = 0; i < bins.length; i++) {
            seen += bins[i];
            if (seen >= Math.max(1, rank)) {
                return Math.min(max, (i + 1) * BIN_NANOS);
            }
        }
        return max;
    }
}
