package org.mbcap.sim.cli;

import java.util.Optional;

/**
 * A one-line tip for a large fast-time run started on G1 (the JVM's default collector): such a
 * run is a one-thread batch job that the throughput collector and huge pages fly a fifth to a
 * third faster on two cores (docs/performance.md). A JVM option, so only the user can set it;
 * {@code bench} sets it for its own fresh JVMs.
 */
final class CollectorTip {

    /** Fleets from this size get the tip: below it a run is over in seconds anyway. */
    static final int FROM_UAVS = 200;

    private CollectorTip() {
    }

    /**
     * Returns the tip for a run of {@code uavs} UAVs, fast-time or not, in a JVM whose
     * collector is {@code collector} (as {@link BenchFork#collector} names it), on a kernel
     * that offers huge pages or not, if it applies.
     */
    static Optional<String> forRun(int uavs, boolean fastTime, String collector,
            boolean hugePages) {
        if (!fastTime || uavs < FROM_UAVS || !collector.equals("G1")) {
            return Optional.empty();
        }
        return Optional.of("mbcap-sim: tip: " + uavs + " UAVs fly about a quarter faster with "
                + "java " + BenchFork.THROUGHPUT_COLLECTOR
                + (hugePages ? " " + BenchFork.HUGE_PAGES : "")
                + " -jar ... (docs/performance.md)");
    }
}
