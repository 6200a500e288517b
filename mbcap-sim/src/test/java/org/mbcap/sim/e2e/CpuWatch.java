package org.mbcap.sim.e2e;

import java.util.List;

/**
 * Samples the CPU time of processes from /proc twice a second, so the share of a core each
 * used is known even after it has exited (its /proc entry then goes).
 */
final class CpuWatch implements AutoCloseable {

    private final List<Process> processes;
    private final double[] first;
    private final double[] last;
    private final long[] firstAt;
    private final long[] lastAt;
    private final Thread sampler;

    private CpuWatch(List<Process> processes) {
        this.processes = List.copyOf(processes);
        int n = processes.size();
        first = new double[n];
        last = new double[n];
        firstAt = new long[n];
        lastAt = new long[n];
        java.util.Arrays.fill(first, Double.NaN);
        sampler = new Thread(this::run, "cpu-watch");
        sampler.setDaemon(true);
    }

    /** Starts sampling {@code processes}. */
    static CpuWatch start(List<Process> processes) {
        CpuWatch w = new CpuWatch(processes);
        w.sample();
        w.sampler.start();
        return w;
    }

    /** Returns the share of one core process {@code i} used between the first and last sample. */
    synchronized double share(int i) {
        return lastAt[i] == firstAt[i] ? Double.NaN
                : (last[i] - first[i]) / ((lastAt[i] - firstAt[i]) / 1e9);
    }

    private void run() {
        while (!Thread.currentThread().isInterrupted()) {
            try {
                Thread.sleep(500);
            } catch (InterruptedException e) {
                return;
            }
            sample();
        }
    }

    private synchronized void sample() {
        long now = System.nanoTime();
        for (int i = 0; i < processes.size(); i++) {
            double s = UavJars.cpuSeconds(processes.get(i).pid());
            if (Double.isNaN(s)) {
                continue;  // gone
            }
            if (Double.isNaN(first[i])) {
                first[i] = s;
                firstAt[i] = now;
            }
            last[i] = s;
            lastAt[i] = now;
        }
    }

    @Override
    public void close() {
        sampler.interrupt();
    }
}
