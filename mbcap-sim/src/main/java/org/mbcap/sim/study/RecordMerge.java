package org.mbcap.sim.study;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.TreeMap;

/**
 * Builds a study's outputs from the records of its runs, found in one or more record folders
 * (each shard's, or one shared). It refuses, saying why, when a run has no complete record,
 * when the records come from different builds, or from a build other than this one: a table
 * always comes from one build's runs.
 */
public final class RecordMerge {

    private RecordMerge() {
    }

    /**
     * Returns the manifest the folders share.
     *
     * @throws StudyException if a folder has none, or two folders hold different studies
     */
    public static Manifest manifest(List<RecordFolder> folders) throws StudyException {
        Manifest first = null;
        RecordFolder firstFolder = null;
        for (RecordFolder f : folders) {
            Manifest m = f.manifest().orElseThrow(() -> new StudyException(f + ": no study.json: "
                    + "not a folder a study was flown into (--out of paper, robustness, sweep)"));
            if (first == null) {
                first = m;
                firstFolder = f;
            } else if (!first.sameAs(m)) {
                throw new StudyException(f + " holds `" + m.study().title() + "` (build "
                        + m.build() + "), " + firstFolder + " `" + first.study().title()
                        + "` (build " + first.build() + "): one merge takes one study");
            }
        }
        if (first == null) {
            throw new StudyException("no record folder given");
        }
        return first;
    }

    /**
     * Merges: reads the result of every run of {@code runs} from {@code folders} and writes
     * the study's outputs into {@code out}.
     */
    public static StudyReport merge(Study study, List<StudyRun> runs, List<RecordFolder> folders,
            Path out) throws StudyException, IOException {
        return study.write(results(study, runs, folders), out);
    }

    /**
     * Reads the result of every run from {@code folders} (the first complete record of this
     * build wins).
     *
     * @throws StudyException if a run has none, or records of other builds stand in the way
     */
    public static StudyResults results(Study study, List<StudyRun> runs,
            List<RecordFolder> folders) throws StudyException, IOException {
        String scope = study.recordScope();
        String build = BuildId.current();
        Map<String, RunRecord> found = new LinkedHashMap<>();
        List<String> missing = new ArrayList<>();
        List<String> failed = new ArrayList<>();
        Map<String, Integer> otherBuilds = new TreeMap<>();
        for (StudyRun run : runs) {
            Optional<RunRecord> use = Optional.empty();
            Optional<RunRecord> failure = Optional.empty();
            Optional<RunRecord> other = Optional.empty();
            for (RecordFolder f : folders) {
                Optional<RunRecord> r = f.read(scope, run.id());
                if (r.isEmpty()) {
                    continue;
                }
                RunRecord rec = r.get();
                if (!rec.build().equals(build)) {
                    other = other.or(() -> r);
                } else if (rec.status() == RunRecord.Status.DONE) {
                    use = r;
                    break;
                } else {
                    failure = failure.or(() -> r);
                }
            }
            if (use.isPresent()) {
                found.put(run.id(), use.get());
            } else if (other.isPresent()) {
                otherBuilds.merge(other.get().build(), 1, Integer::sum);
            } else if (failure.isPresent()) {
                failed.add(run.id() + " (" + failure.get().error() + ")");
            } else {
                missing.add(run.id());
            }
        }
        List<String> parts = new ArrayList<>();
        if (!missing.isEmpty()) {
            parts.add(missing.size() + " have no record (" + first(missing) + ")");
        }
        if (!failed.isEmpty()) {
            parts.add(failed.size() + " failed (" + first(failed) + ")");
        }
        String incomplete = "of the " + runs.size() + " runs of `" + study.definition().title()
                + "`, " + String.join(" and ", parts);
        if (!otherBuilds.isEmpty()) {
            throw new StudyException(otherBuilds(otherBuilds, found.size(), build)
                    + (parts.isEmpty() ? "" : "; and " + incomplete));
        }
        if (!parts.isEmpty()) {
            throw new StudyException(incomplete + ": fly their shards again; `mbcap-sim status "
                    + "DIR` lists them");
        }
        return new StudyResults(found);
    }

    private static String otherBuilds(Map<String, Integer> other, int ours, String build) {
        List<String> parts = new ArrayList<>();
        other.forEach((b, n) -> parts.add(b + " (" + n + " runs)"));
        if (ours == 0 && other.size() == 1) {
            return "the records were flown by build " + parts.get(0) + "; this is build "
                    + build + ": merge them with the jar that flew them";
        }
        if (ours > 0) {
            parts.add(0, build + " (" + ours + " runs, this build)");
        }
        return "records of different builds: " + String.join(", ", parts) + "; merging them is "
                + "refused: fly the study with one build";
    }

    private static String first(List<String> ids) {
        return ids.size() == 1 ? ids.get(0) : ids.get(0) + ", ...";
    }
}
