package org.mbcap.sim.paper;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.mbcap.sim.study.Study;
import org.mbcap.sim.study.StudyDefinition;
import org.mbcap.sim.study.StudyReport;
import org.mbcap.sim.study.StudyResults;
import org.mbcap.sim.study.StudyRun;

/**
 * The paper's Section 5 as a study: the runs of the named tables and figures (a run that two
 * of them need, such as the fleets of Table 4 and Table 5, listed once), and paper.md, its CSVs,
 * SVGs and index.html made from their results.
 */
public final class PaperStudy implements Study {

    /** The study's kind, as {@code study.json} names it. */
    public static final String KIND = "paper";

    /** The repetitions of the two-UAV experiments (Tables 1 and 2, Figs. 5-8) unless told. */
    public static final int DEFAULT_REPS = PaperContext.DEFAULT_REPS;

    /** The random fleets per size (Tables 4 and 5, Figs. 16-19) unless told: the paper's 12. */
    public static final int PAPER_FLEET_REPS = PaperContext.PAPER_FLEET_REPS;

    private final List<String> keys;
    private final int reps;
    private final int fleetReps;
    private final long seed;
    private final boolean quick;

    private PaperStudy(List<String> keys, int reps, int fleetReps, long seed, boolean quick) {
        if (keys.isEmpty() || !PaperCatalogue.keys().containsAll(keys)) {
            throw new IllegalArgumentException("paper sections are " + PaperCatalogue.keys()
                    + ", were " + keys);
        }
        if (reps < 1 || fleetReps < 1) {
            throw new IllegalArgumentException("--reps must be >= 1");
        }
        this.keys = List.copyOf(keys);
        this.reps = reps;
        this.fleetReps = fleetReps;
        this.seed = seed;
        this.quick = quick;
    }

    /**
     * The sections {@code keys} (see {@link PaperCatalogue}) with {@code reps} repetitions of
     * every experiment, the random fleets included, from {@code seed} (what {@code --reps}
     * asks for).
     *
     * @param quick the reduced variant the test suite runs: short missions, coarse grids
     */
    public static PaperStudy of(List<String> keys, int reps, long seed, boolean quick) {
        return new PaperStudy(keys, reps, reps, seed, quick);
    }

    /**
     * The sections {@code keys} with {@code reps} repetitions of the two-UAV experiments and
     * {@code fleetReps} random fleets per size, from {@code seed}.
     *
     * @param quick the reduced variant the test suite runs: short missions, coarse grids
     */
    public static PaperStudy of(List<String> keys, int reps, int fleetReps, long seed,
            boolean quick) {
        return new PaperStudy(keys, reps, fleetReps, seed, quick);
    }

    /** Rebuilds the study {@link #definition()} describes. */
    public static PaperStudy of(StudyDefinition d) {
        ObjectNode a = d.arguments();
        List<String> keys = new ArrayList<>();
        a.path("sections").forEach(k -> keys.add(k.asText()));
        int reps = a.path("reps").asInt();
        // A definition from before the fleets had their own count flew every experiment reps
        // times.
        return new PaperStudy(keys, reps, a.path("fleetReps").asInt(reps),
                a.path("seed").asLong(), a.path("quick").asBoolean());
    }

    @Override
    public StudyDefinition definition() {
        ObjectNode a = JsonNodeFactory.instance.objectNode();
        keys.forEach(a.putArray("sections")::add);
        a.put("reps", reps);
        a.put("fleetReps", fleetReps);
        a.put("seed", seed);
        a.put("quick", quick);
        return new StudyDefinition(KIND, a, String.format(Locale.ROOT, "paper %s%s --seed %d%s",
                String.join(" ", keys), repsArgument(), seed, quick ? " --quick" : ""));
    }

    /** How the command line asks for these repetitions: nothing for the defaults. */
    private String repsArgument() {
        if (reps == fleetReps) {
            return " --reps " + reps;
        }
        if (reps == DEFAULT_REPS && fleetReps == PAPER_FLEET_REPS) {
            return "";
        }
        // Only the API asks for this: the command line's --reps sets both.
        return " --reps " + reps + " (random fleets: " + fleetReps + ")";
    }

    @Override
    public List<StudyRun> runs() {
        PaperContext ctx = new PaperContext(reps, fleetReps, seed, quick);
        Set<String> ids = new LinkedHashSet<>();
        List<StudyRun> runs = new ArrayList<>();
        for (String key : keys) {
            for (PaperRun<?> r : PaperCatalogue.runs(key, ctx)) {
                if (ids.add(r.id())) {
                    runs.add(r.toStudyRun());
                }
            }
        }
        return runs;
    }

    @Override
    public StudyReport write(StudyResults results, Path out) throws IOException {
        PaperContext ctx = new PaperContext(reps, fleetReps, seed, quick).withResults(results);
        List<Section> sections = new ArrayList<>();
        for (String key : keys) {
            sections.add(PaperCatalogue.produce(key, ctx));
        }
        // Wall times vary from run to run and shard to shard: the command prints them, and
        // each run's record keeps its own; the report keeps what the same seed reproduces.
        String summary = String.format(Locale.ROOT, "`%s`: %d repetition(s) of the two-UAV "
                + "experiments, %d random fleet(s) per size, flown by %s; %d runs, %.0f s of "
                + "flight simulated.", definition().title(), reps, fleetReps,
                PaperContext.PROFILE.name(), results.runs(), results.simulatedSeconds());
        if (quick) {
            summary += " The quick variant flies short missions on coarse grids: its "
                    + "figures show that every step runs, not what the paper found, so its "
                    + "verdicts are expected to differ.";
        }
        Path md = PaperReport.write(out, sections, summary);
        if (!quick) {
            // The commit and the model sources' fingerprint, from the checkout that writes the
            // report: the same for the unsharded run and for a merge of its shards in that
            // checkout, so both leave the same bytes. A merge is refused unless this build
            // flew every record (BuildId), so the sources it finds are the ones that flew.
            ModelFingerprint.record(out);
        }
        return StudyReport.of(md);
    }
}
