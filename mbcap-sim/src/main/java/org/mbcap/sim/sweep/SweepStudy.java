package org.mbcap.sim.sweep;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.mbcap.sim.run.RunMetrics;
import org.mbcap.sim.run.RunOptions;
import org.mbcap.sim.run.Simulation;
import org.mbcap.sim.run.SimulationResult;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioException;
import org.mbcap.sim.study.Flown;
import org.mbcap.sim.study.ResultJson;
import org.mbcap.sim.study.Study;
import org.mbcap.sim.study.StudyDefinition;
import org.mbcap.sim.study.StudyReport;
import org.mbcap.sim.study.StudyResults;
import org.mbcap.sim.study.StudyRun;

/**
 * A sweep as a study: every grid point flown with every seed, in fast time, keeping the
 * fleet's metrics of each run; sweep.csv, sweep.md and sweep.svg made from them.
 */
public final class SweepStudy implements Study {

    /** The study's kind, as {@code study.json} names it. */
    public static final String KIND = "sweep";

    /**
     * What a sweep keeps of a run: the fleet's numbers ({@code metrics.json}'s "fleet"), and
     * the means over the UAVs that finished.
     *
     * @param fleet the fleet's metrics
     * @param meanFlightTime mean flight time of the UAVs that finished [s]; null if none did
     * @param meanPathLength mean distance flown, all UAVs [m]
     */
    record Kept(RunMetrics.Fleet fleet, Double meanFlightTime, double meanPathLength) {
    }

    private final Sweep sweep;

    private SweepStudy(Sweep sweep) {
        this.sweep = sweep;
    }

    /** The study of the sweep in {@code file}, read and checked. */
    public static SweepStudy load(Path file) throws ScenarioException {
        return new SweepStudy(SweepLoader.load(file));
    }

    /**
     * Rebuilds the study {@link #definition()} describes, from the sweep file it names.
     *
     * @throws ScenarioException if the file cannot be read or is no longer valid
     */
    public static SweepStudy of(StudyDefinition d) throws ScenarioException {
        return load(Path.of(d.arguments().path("file").asText()));
    }

    /** Returns the sweep. */
    public Sweep sweep() {
        return sweep;
    }

    /**
     * Returns the definition: the sweep file and a hash of its bytes and its scenario's, so a
     * sweep edited between its shards and their merge is a different study.
     */
    @Override
    public StudyDefinition definition() {
        ObjectNode a = JsonNodeFactory.instance.objectNode();
        a.put("file", sweep.file().toString());
        a.put("sha256", sweep.fingerprint());
        return new StudyDefinition(KIND, a, "sweep " + sweep.file().getFileName());
    }

    /** Returns sweep-HASH: run ids name grid points, which mean something in one sweep only. */
    @Override
    public String recordScope() {
        return KIND + "-" + sweep.fingerprint();
    }

    @Override
    public List<StudyRun> runs() {
        RunOptions lean = new RunOptions(0, false, Optional.empty(), Optional.empty(),
                () -> false);
        List<StudyRun> runs = new ArrayList<>();
        for (Sweep.Point p : sweep.points()) {
            for (long seed : sweep.seeds()) {
                Scenario s = p.scenario().withSeed(seed);
                runs.add(new StudyRun(id(p, seed), describe(p, s), () -> {
                    SimulationResult r = new Simulation(s, lean).run();
                    return new Flown(ResultJson.toJson(kept(r)), r.simulatedSeconds());
                }));
            }
        }
        return runs;
    }

    /** Returns the id of grid point {@code p} flown with {@code seed}. */
    static String id(Sweep.Point p, long seed) {
        return p.id() + ",seed=" + seed;
    }

    private static String describe(Sweep.Point p, Scenario s) {
        String uavs = s.randomFleet().map(f -> "a random fleet of " + f.uavs() + " UAVs")
                .orElse(s.uavs().size() + " UAVs");
        return s.name() + " with " + p.id() + ", seed " + s.seed() + ", " + s.protocol().label()
                + ", " + uavs;
    }

    private static Kept kept(SimulationResult r) {
        RunMetrics m = RunMetrics.of(r);
        double flight = 0;
        double path = 0;
        int finished = 0;
        for (RunMetrics.Uav u : m.uavs()) {
            path += u.pathLength();
            if (u.flightTime() != null) {
                flight += u.flightTime();
                finished++;
            }
        }
        return new Kept(m.fleet(), finished == 0 ? null : flight / finished,
                m.uavs().isEmpty() ? 0 : path / m.uavs().size());
    }

    @Override
    public StudyReport write(StudyResults results, Path out) throws IOException {
        return StudyReport.of(SweepReport.write(sweep, results, out));
    }
}
