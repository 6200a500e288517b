package org.mbcap.sim.e2e;

import java.util.Arrays;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import org.mbcap.copter.FlightMode;
import org.mbcap.sim.sitl.SitlCopter;
import org.mbcap.sim.sitl.SitlServer;
import org.mbcap.sim.sitl.VehicleState;
import org.mbcap.sim.world.CollisionMonitor;

/**
 * Watches the true positions of a {@link SitlServer}'s copters, every 100 ms on its own
 * thread, with the paper's collision monitor (soft < 5 m, hard < 4 m): what really happened,
 * whatever the UAVs' telemetry or logs say. Also notes when each copter first flew in AUTO.
 */
final class GroundTruth implements AutoCloseable {

    private static final long PERIOD_MILLIS = 100;

    private final SitlServer server;
    private final CollisionMonitor monitor;
    private final long startNanos = System.nanoTime();
    private final double[] autoAt;
    private final ScheduledExecutorService sampler = Executors.newSingleThreadScheduledExecutor(
            r -> {
                Thread t = new Thread(r, "ground-truth");
                t.setDaemon(true);
                return t;
            });
    private long samples;
    private RuntimeException failure;

    private GroundTruth(SitlServer server, long[] ids) {
        this.server = server;
        this.monitor = CollisionMonitor.paper(ids);
        this.autoAt = new double[ids.length];
        Arrays.fill(autoAt, Double.NaN);
    }

    /** Starts watching copter i of {@code server} as UAV {@code ids[i]}. */
    static GroundTruth watch(SitlServer server, long[] ids) {
        GroundTruth g = new GroundTruth(server, ids);
        g.sampler.scheduleAtFixedRate(g::sample, 0, PERIOD_MILLIS, TimeUnit.MILLISECONDS);
        return g;
    }

    private synchronized void sample() {
        try {
            sampleOnce();
        } catch (RuntimeException e) {
            // A scheduled task that throws is cancelled silently: keep the reason instead.
            if (failure == null) {
                failure = e;
            }
        }
    }

    private void sampleOnce() {
        double t = seconds();
        for (int i = 0; i < autoAt.length; i++) {
            SitlCopter c = server.copter(i);
            VehicleState s = c.state();
            boolean airborne = s.armed() && !s.landed();
            monitor.place(i, c.truePosition(), airborne, s.mode() == FlightMode.LAND);
            if (Double.isNaN(autoAt[i]) && s.mode() == FlightMode.AUTO && airborne) {
                autoAt[i] = t;
            }
        }
        monitor.check(t);
        samples++;
    }

    /** Returns the seconds since watching started. */
    double seconds() {
        return (System.nanoTime() - startNanos) / 1e9;
    }

    /** Returns the monitor (read it after {@link #close()}). */
    synchronized CollisionMonitor monitor() {
        return monitor;
    }

    /** Returns the first failure of a sample, or null. */
    synchronized RuntimeException failure() {
        return failure;
    }

    /** Returns how many times the fleet was sampled. */
    synchronized long samples() {
        return samples;
    }

    /** Returns when copter {@code i} first flew in AUTO [s since watching started], or NaN. */
    synchronized double autoAt(int i) {
        return autoAt[i];
    }

    /** Stops watching and ends the open collision events. */
    @Override
    public void close() {
        sampler.shutdown();
        try {
            sampler.awaitTermination(5, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        synchronized (this) {
            monitor.finish(seconds());
        }
    }
}
