package org.mbcap.sim.paper;

import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.BiFunction;
import java.util.function.Function;
import org.mbcap.sim.run.RunOptions;
import org.mbcap.sim.run.Simulation;
import org.mbcap.sim.run.SimulationResult;
import org.mbcap.sim.scenario.Scenario;

/**
 * Flies independent fast-time runs side by side on all cores (each run is deterministic on
 * its own), keeping of each result only what the caller extracts, in submission order.
 */
final class Runs implements AutoCloseable {

    private final ExecutorService pool;
    private final PrintWriter progress;
    private final AtomicInteger done = new AtomicInteger();
    private long simulatedNanos;
    private long wallNanos;
    private int total;

    Runs(int threads, PrintWriter progress) {
        this.pool = Executors.newFixedThreadPool(threads, r -> {
            Thread t = new Thread(r, "paper-run");
            t.setDaemon(true);
            return t;
        });
        this.progress = progress;
    }

    /** Flies every scenario with {@code options}, returning {@code keep} of each result. */
    <T> List<T> map(String what, List<Scenario> scenarios, RunOptions options,
            Function<SimulationResult, T> keep) {
        return mapRuns(what, scenarios, options, (sim, r) -> keep.apply(r));
    }

    /** As {@link #map}, but {@code keep} also sees the run itself (its fault report). */
    <T> List<T> mapRuns(String what, List<Scenario> scenarios, RunOptions options,
            BiFunction<Simulation, SimulationResult, T> keep) {
        List<Future<T>> futures = new ArrayList<>();
        synchronized (this) {
            total += scenarios.size();
        }
        for (Scenario s : scenarios) {
            futures.add(pool.submit(() -> {
                Simulation sim = new Simulation(s, options);
                SimulationResult r = sim.run();
                synchronized (this) {
                    simulatedNanos += Math.round(r.simulatedSeconds() * 1e9);
                    wallNanos += Math.round(r.wallSeconds() * 1e9);
                }
                int n = done.incrementAndGet();
                synchronized (progress) {
                    progress.printf(Locale.ROOT, "\r  %-8s run %d of %d   ", what, n, total);
                    progress.flush();
                }
                return keep.apply(sim, r);
            }));
        }
        List<T> out = new ArrayList<>(futures.size());
        for (Future<T> f : futures) {
            try {
                out.add(f.get());
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("interrupted", e);
            } catch (ExecutionException e) {
                throw new IllegalStateException("a run failed: " + e.getCause(), e.getCause());
            }
        }
        return out;
    }

    /** Returns the simulated seconds flown so far, all runs together. */
    synchronized double simulatedSeconds() {
        return simulatedNanos / 1e9;
    }

    /** Returns the wall seconds the runs took, summed over the runs (not elapsed). */
    synchronized double runSeconds() {
        return wallNanos / 1e9;
    }

    /** Returns the runs flown so far. */
    int runs() {
        return done.get();
    }

    @Override
    public void close() {
        pool.shutdownNow();
    }
}
