package org.mbcap.sim.paper;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import org.mbcap.sim.study.Study;
import org.mbcap.sim.study.StudyDefinition;
import org.mbcap.sim.study.StudyReport;
import org.mbcap.sim.study.StudyResults;
import org.mbcap.sim.study.StudyRun;

/**
 * The robustness matrix of issue 7 as a study ({@link RobustnessMatrix}): its runs, and
 * robustness.csv, an SVG a fault and robustness.md made from their results.
 */
public final class RobustnessStudy implements Study {

    /** The study's kind, as {@code study.json} names it. */
    public static final String KIND = "robustness";

    private final int reps;
    private final long seed;
    private final boolean quick;

    private RobustnessStudy(int reps, long seed, boolean quick) {
        if (reps < 1) {
            throw new IllegalArgumentException("--reps must be >= 1");
        }
        this.reps = reps;
        this.seed = seed;
        this.quick = quick;
    }

    /**
     * The matrix with {@code reps} repetitions a cell from {@code seed}.
     *
     * @param quick a subset of levels in scenarios 1 and 3, for tests
     */
    public static RobustnessStudy of(int reps, long seed, boolean quick) {
        return new RobustnessStudy(reps, seed, quick);
    }

    /** Rebuilds the study {@link #definition()} describes. */
    public static RobustnessStudy of(StudyDefinition d) {
        ObjectNode a = d.arguments();
        return new RobustnessStudy(a.path("reps").asInt(), a.path("seed").asLong(),
                a.path("quick").asBoolean());
    }

    @Override
    public StudyDefinition definition() {
        ObjectNode a = JsonNodeFactory.instance.objectNode();
        a.put("reps", reps);
        a.put("seed", seed);
        a.put("quick", quick);
        return new StudyDefinition(KIND, a, String.format(Locale.ROOT, "robustness --reps %d "
                + "--seed %d%s", reps, seed, quick ? " --quick" : ""));
    }

    @Override
    public List<StudyRun> runs() {
        return RobustnessMatrix.runs(reps, seed, quick).stream().map(PaperRun::toStudyRun)
                .toList();
    }

    @Override
    public StudyReport write(StudyResults results, Path out) throws IOException {
        List<RobustnessMatrix.Run> runs = new ArrayList<>();
        for (PaperRun<RobustnessMatrix.Run> r : RobustnessMatrix.runs(reps, seed, quick)) {
            runs.add(results.result(r.id(), r.type()));
        }
        boolean holds = RobustnessMatrix.write(runs, reps, seed, quick, out);
        return new StudyReport(out.resolve("robustness.md"), holds, Optional.of(holds
                ? "Every check holds" : "A CHECK FAILS"));
    }
}
