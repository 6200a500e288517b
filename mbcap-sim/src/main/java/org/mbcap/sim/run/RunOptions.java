package org.mbcap.sim.run;

import java.util.Optional;
import java.util.function.BooleanSupplier;
import org.mbcap.log.JsonlEventLog;

/**
 * What a run records and who watches it.
 *
 * @param trackEvery keep every n-th telemetry sample of each UAV's path (1 = all, 4 Hz;
 *     0 = none)
 * @param recordBeacons keep every built beacon, for the prediction-error figures
 * @param eventLog where events go, if anywhere
 * @param progress who hears about progress, if anyone
 * @param interrupted polled about every simulated second; true ends the run early
 * @param threads threads a fast-time run may fly on: 1, or 2 to put the protocol nodes' work
 *     on a second thread, with the same outputs to the bit (docs/performance.md, "Two
 *     threads")
 */
public record RunOptions(int trackEvery, boolean recordBeacons, Optional<JsonlEventLog> eventLog,
        Optional<Progress> progress, BooleanSupplier interrupted, int threads) {

    /** Checks the thread count. */
    public RunOptions {
        if (threads < 1 || threads > 2) {
            throw new IllegalArgumentException("a run flies on 1 or 2 threads: " + threads);
        }
    }

    /** As above, on one thread. */
    public RunOptions(int trackEvery, boolean recordBeacons, Optional<JsonlEventLog> eventLog,
            Optional<Progress> progress, BooleanSupplier interrupted) {
        this(trackEvery, recordBeacons, eventLog, progress, interrupted, 1);
    }

    /** Receives progress reports, about once every two seconds of wall time. */
    @FunctionalInterface
    public interface Progress {
        /**
         * Reports {@code simSeconds} simulated so far of at most {@code limitSeconds}, at
         * {@code realTimeFactor} times real time, with the collisions so far and the UAVs
         * still flying.
         */
        void report(double simSeconds, double limitSeconds, double realTimeFactor,
                long softCollisions, long hardCollisions, int flying);
    }

    /** Records everything, tells no one: for tests. */
    public static RunOptions quiet() {
        return new RunOptions(1, true, Optional.empty(), Optional.empty(), () -> false);
    }

    /** Returns a copy with the given track recording. */
    public RunOptions withTrackEvery(int every) {
        return new RunOptions(every, recordBeacons, eventLog, progress, interrupted, threads);
    }

    /** Returns a copy recording beacons or not. */
    public RunOptions withRecordBeacons(boolean on) {
        return new RunOptions(trackEvery, on, eventLog, progress, interrupted, threads);
    }
}
