package org.mbcap.sim.study;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

/**
 * A study: a stable, ordered list of independent runs, and the outputs (tables, CSVs, SVGs,
 * reports) made from their results. Each run is deterministic on its own, so where and in
 * which order the runs fly changes nothing in the outputs.
 *
 * <p>A new study implements this interface and gets a line in the CLI's study catalogue (which
 * rebuilds a study from its {@link #definition()}); the shards, records, merge and status come
 * with it (docs/cluster.md, "A new study").
 */
public interface Study {

    /** Returns what rebuilds this study: its kind and arguments, and a title for people. */
    StudyDefinition definition();

    /**
     * Returns the scope of the run ids: a run id names the same flight in every study of one
     * scope, so their records are shared (flying {@code paper table4} after {@code paper
     * table5} into one folder reuses the fleets). The kind, unless ids depend on more.
     */
    default String recordScope() {
        return definition().kind();
    }

    /** Returns the runs, in a stable order: the same definition gives the same list. */
    List<StudyRun> runs();

    /**
     * Writes the outputs into {@code out} from the result of every run of {@link #runs()};
     * writes the same bytes for the same results.
     */
    StudyReport write(StudyResults results, Path out) throws IOException;
}
