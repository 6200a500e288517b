package org.mbcap.sim.copter;

/**
 * Remembers the recent true states so a telemetry sample can report the state as it was
 * {@code latency} ago (GPS delay plus link; reference §1.7 and SIM_GPS_DELAY of §7.1). A
 * fixed ring of primitive arrays: recording allocates nothing.
 */
final class TelemetryDelayLine {

    private final long[] time;
    private final double[][] values;
    private int head = -1;
    private int size;

    /** Number of values in one state: position x, y, z and velocity x, y, z. */
    static final int WIDTH = 6;

    /** Creates a line with room for {@code capacity} states. */
    TelemetryDelayLine(int capacity) {
        time = new long[capacity];
        values = new double[capacity][WIDTH];
    }

    /** Records the position and velocity at time {@code t} (times must not decrease). */
    void record(long t, double x, double y, double z, double vx, double vy, double vz) {
        head = (head + 1) % time.length;
        time[head] = t;
        double[] v = values[head];
        v[0] = x;
        v[1] = y;
        v[2] = z;
        v[3] = vx;
        v[4] = vy;
        v[5] = vz;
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
                    System.arraycopy(values[i], 0, out, 0, out.length);
                } else {
                    double w = (double) (t - time[i]) / (time[newer] - time[i]);
                    for (int j = 0; j < out.length; j++) {
                        out[j] = values[i][j] + w * (values[newer][j] - values[i][j]);
                    }
                }
                return;
            }
            newer = i;
        }
        System.arraycopy(values[newer], 0, out, 0, out.length);
    }
}
