package org.mbcap.sim.paper;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.mbcap.sim.run.RunMetrics;
import org.mbcap.sim.run.RunOptions;
import org.mbcap.sim.run.SimulationResult;
import org.mbcap.sim.scenario.Protocol;
import org.mbcap.sim.world.CollisionMonitor;

/**
 * The scalability study of paper §5.4: random fleets of 25, 50, 75 and 100 UAVs
 * (Algorithms 1-2), each flown without protocol, with MBCAP-i and with MBCAP-e, for each
 * repetition. The same seed gives the same fleet under all three, so per-UAV overheads compare
 * a UAV with itself.
 */
final class FleetStudy {

    /** What one UAV did in one run. */
    record Uav(long id, double flightTime, double pathLength, int risks, boolean finished) {
    }

    /** What one fleet did in one run. */
    record Run(int size, long seed, Protocol protocol, long softCollisions, long hardCollisions,
            int risks, int deadlocksSolved, int deadlocksFailed, Map<Long, Uav> uavs,
            double simulatedSeconds) {
    }

    private final List<Run> runs;

    private FleetStudy(List<Run> runs) {
        this.runs = List.copyOf(runs);
    }

    /**
     * Returns the runs of the study: every fleet size, repetition and protocol; the quick
     * variant's fleets (shorter missions) have their own ids.
     */
    static List<PaperRun<Run>> runs(PaperContext ctx) {
        RunOptions lean = new RunOptions(0, false, Optional.empty(), Optional.empty(),
                () -> false);
        List<PaperRun<Run>> runs = new ArrayList<>();
        for (int size : PaperContext.FLEET_SIZES) {
            for (long seed : ctx.fleetSeeds()) {
                for (Protocol p : List.of(Protocol.NONE, Protocol.MBCAP_I, Protocol.MBCAP_E)) {
                    runs.add(PaperRun.of((ctx.quick() ? "fleet-quick." : "fleet.") + size + "."
                            + p.label() + ".seed" + seed, ctx.fleet(size, p, seed), lean,
                            Run.class, FleetStudy::run));
                }
            }
        }
        return runs;
    }

    /** Returns the study, from the results of its runs. */
    static FleetStudy of(PaperContext ctx) {
        return new FleetStudy(ctx.results(runs(ctx)));
    }

    private static Run run(SimulationResult r) {
        RunMetrics m = RunMetrics.of(r);
        Map<Long, Uav> uavs = new LinkedHashMap<>();
        for (RunMetrics.Uav u : m.uavs()) {
            uavs.put(u.id(), new Uav(u.id(), u.flightTime() == null ? Double.NaN
                    : u.flightTime(), u.pathLength(), u.risksDetected(), u.finished()));
        }
        // Table 4 counts the paper's way, without landing UAVs (labelled in the table).
        return new Run(r.uavs().size(), r.scenario().seed(), r.scenario().protocol(),
                r.collisionsWithoutLanding(CollisionMonitor.Severity.SOFT),
                r.collisionsWithoutLanding(CollisionMonitor.Severity.HARD),
                m.fleet().risksDetected(),
                m.fleet().deadlocksSolved(), m.fleet().deadlocksFailed(), uavs,
                r.simulatedSeconds());
    }

    /** Returns the runs of fleet size {@code size} flown with {@code p}, one per seed. */
    List<Run> of(int size, Protocol p) {
        return runs.stream().filter(r -> r.size() == size && r.protocol() == p).toList();
    }

    /** Returns the run without protocol of the same fleet as {@code run}. */
    Run reference(Run run) {
        return runs.stream().filter(r -> r.size() == run.size() && r.seed() == run.seed()
                && r.protocol() == Protocol.NONE).findFirst().orElseThrow();
    }

    /** Returns every run flown with {@code p}. */
    List<Run> all(Protocol p) {
        return runs.stream().filter(r -> r.protocol() == p).toList();
    }
}
