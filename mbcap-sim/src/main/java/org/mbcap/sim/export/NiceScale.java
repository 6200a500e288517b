package org.mbcap.sim.export;

import java.util.ArrayList;
import java.util.List;

/**
 * An axis range with "nice" tick marks: steps of 1, 2 or 5 times a power of ten, after
 * Heckbert, "Nice numbers for graph labels", Graphics Gems I (1990), loose labelling.
 *
 * @param min the first tick, at or below the data
 * @param max the last tick, at or above the data
 * @param step the distance between ticks
 */
record NiceScale(double min, double max, double step) {

    /**
     * Returns the scale that covers {@code lo..hi} with about {@code ticks} ticks; an empty
     * range is widened around its value.
     */
    static NiceScale covering(double lo, double hi, int ticks) {
        if (!Double.isFinite(lo) || !Double.isFinite(hi)) {
            lo = 0;
            hi = 1;
        }
        if (hi < lo) {
            double swap = lo;
            lo = hi;
            hi = swap;
        }
        if (hi - lo < 1e-12 * Math.max(1, Math.abs(hi))) {
            double pad = lo == 0 ? 1 : Math.abs(lo) * 0.1;
            lo -= pad;
            hi += pad;
        }
        double step = niceStep(hi - lo, ticks);
        return new NiceScale(Math.floor(lo / step + 1e-9) * step,
                Math.ceil(hi / step - 1e-9) * step, step);
    }

    /** Returns a nice step that cuts {@code range} into about {@code ticks - 1} parts. */
    static double niceStep(double range, int ticks) {
        return nice(nice(range, false) / Math.max(1, ticks - 1), true);
    }

    /**
     * Returns the largest nice number (1, 2 or 5 times a power of ten) not above {@code x};
     * for scale bars, whose length must fit the space given.
     */
    static double niceFloor(double x) {
        double exp = Math.floor(Math.log10(x));
        double f = x / Math.pow(10, exp);
        double nf = f >= 5 ? 5 : f >= 2 ? 2 : 1;
        return nf * Math.pow(10, exp);
    }

    /** Returns the ticks from {@link #min()} to {@link #max()}. */
    List<Double> ticks() {
        return ticksWithin(min, max);
    }

    /** Returns the multiples of {@link #step()} within {@code lo..hi}. */
    List<Double> ticksWithin(double lo, double hi) {
        List<Double> ticks = new ArrayList<>();
        long first = (long) Math.ceil(lo / step - 1e-9);
        long last = (long) Math.floor(hi / step + 1e-9);
        for (long i = first; i <= last && ticks.size() < 1000; i++) {
            double v = i * step;
            ticks.add(Math.abs(v) < step * 1e-9 ? 0.0 : v);
        }
        return ticks;
    }

    /** Formats a tick value with as many decimals as the step needs. */
    String label(double v) {
        int decimals = (int) Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
        return Decimals.fixed(v, decimals);
    }

    private static double nice(double x, boolean round) {
        double exp = Math.floor(Math.log10(x));
        double f = x / Math.pow(10, exp);
        double nf;
        if (round) {
            nf = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
        } else {
            nf = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
        }
        return nf * Math.pow(10, exp);
    }
}
