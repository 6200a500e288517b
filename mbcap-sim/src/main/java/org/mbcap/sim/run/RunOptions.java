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
 */
public record RunOptions(int trackEvery, boolean recordBeacons, Optional<JsonlEventLog> eventLog,
        Optional<Progress> progress, BooleanSupplier interrupted) {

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
}
