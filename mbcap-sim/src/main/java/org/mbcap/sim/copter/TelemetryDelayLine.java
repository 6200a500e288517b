package org.mbcap.sim.copter;

/**
 * Remembers the recent true states so a telemetry sample can report the state as it was
 * {@code latency} ago (GPS delay plus link; reference §1.7 and SIM_GPS_DELAY of §7.1). A
 * fixed ring of primitive arrays: recording allocates nothing, and one record writes one
 * contiguous run of a flat array (a physics step records every copter of the fleet).
 */
final class TelemetryDelayLine {

    private final long[] time;
    /** State k occupies {@code values[k * WIDTH .. k * WIDTH + WIDTH - 1]}. */
    private final double[] values;
    private int head = -1;
    private int size;

    /** Number of values in one state: position x, y, z and velocity x, y, z. */
    static final int WIDTH = 6;

    /** Creates a line with room for {@code capacity} states. */
    TelemetryDelayLine(int capacity) {
        time = new long[capacity];
        values = new double[capacity * WIDTH];
    }

    /** Records the position and velocity at time {@code t} (times must not decrease). */
    void record(long t, double x, double y, double z, double vx, double vy, double vz) {
        head = head + 1 == time.length ? 0 : head + 1;
        time[head] = t;
        double[] v = values;
        int b = head * WIDTH;
        v[b] = x;
        v[b + 1] = y;
        v[b + 2] = z;
        v[b + 3] = vx;
        v[b + 4] = vy;
        v[b + 5] = vz;
        if (size < time.length) {
            size++;
        }
    }

    /**
     * Writes into {@code out} the state at time {@code t}, interpolated between the records
     * around it; the oldest record if {@code t} is older, the newest if it is newer.
     */
    void lookup(long t, double[] out) {
        int newer = head;
        for (int k = 0; k < size; k++) {
            int i = Math.floorMod(head - k, time.length);
            if (time[i] <= t) {
                if (i == newer || time[newer] == time[i]) {
                    System.arraycopy(values, i * WIDTH, out, 0, out.length);
                } else {
                    double w = (double) (t - time[i]) / (time[newer] - time[i]);
                    int bi = i * WIDTH;
                    int bn = newer * WIDTH;
                    for (int j = 0; j < out.length; j++) {
                        out[j] = values[bi + j] + w * (values[bn + j] - values[bi + j]);
                    }
                }
                return;
            }
            newer = i;
        }
        System.arraycopy(values, newer * WIDTH, out, 0, out.length);
    }
}
