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

    private final List<String> keys;
    private final int reps;
    private final long seed;
    private final boolean quick;

    private PaperStudy(List<String> keys, int reps, long seed, boolean quick) {
        if (keys.isEmpty() || !PaperCatalogue.keys().containsAll(keys)) {
            throw new IllegalArgumentException("paper sections are " + PaperCatalogue.keys()
                    + ", were " + keys);
        }
        if (reps < 1) {
            throw new IllegalArgumentException("--reps must be >= 1");
        }
        this.keys = List.copyOf(keys);
        this.reps = reps;
        this.seed = seed;
        this.quick = quick;
    }

    /**
     * The sections {@code keys} (see {@link PaperCatalogue}) with {@code reps} repetitions from
     * {@code seed}.
     *
     * @param quick the reduced variant the test suite runs: short missions, coarse grids
     */
    public static PaperStudy of(List<String> keys, int reps, long seed, boolean quick) {
        return new PaperStudy(keys, reps, seed, quick);
    }

    /** Rebuilds the study {@link #definition()} describes. */
    public static PaperStudy of(StudyDefinition d) {
        ObjectNode a = d.arguments();
        List<String> keys = new ArrayList<>();
        a.path("sections").forEach(k -> keys.add(k.asText()));
        return new PaperStudy(keys, a.path("reps").asInt(), a.path("seed").asLong(),
                a.path("quick").asBoolean());
    }

    @Override
    public StudyDefinition definition() {
        ObjectNode a = JsonNodeFactory.instance.objectNode();
        keys.forEach(a.putArray("sections")::add);
        a.put("reps", reps);
        a.put("seed", seed);
        a.put("quick", quick);
        return new StudyDefinition(KIND, a, String.format(Locale.ROOT, "paper %s --reps %d "
                + "--seed %d%s", String.join(" ", keys), reps, seed, quick ? " --quick" : ""));
    }

    @Override
    public List<StudyRun> runs() {
        PaperContext ctx = new PaperContext(reps, seed, quick);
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
        PaperContext ctx = new PaperContext(reps, seed, quick).withResults(results);
        List<Section> sections = new ArrayList<>();
        for (String key : keys) {
            sections.add(PaperCatalogue.produce(key, ctx));
        }
        // Wall times vary from run to run and shard to shard: the command prints them, and
        // each run's record keeps its own; the report keeps what the same seed reproduces.
        String summary = String.format(Locale.ROOT, "`%s`: %d runs, %.0f s of flight "
                + "simulated.", definition().title(), results.runs(),
                results.simulatedSeconds());
        if (quick) {
            summary += " The quick variant flies short missions on coarse grids: its "
                    + "figures show that every step runs, not what the paper found, so its "
                    + "verdicts are expected to differ.";
        }
        return StudyReport.of(PaperReport.write(out, sections, summary));
    }
}
