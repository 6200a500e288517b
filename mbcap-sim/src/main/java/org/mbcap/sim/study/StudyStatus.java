package org.mbcap.sim.study;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

/**
 * How far a study is, across its record folders: which runs are done, which failed (and why),
 * which have records of another build than the study's, which are missing.
 *
 * @param manifest the study and the build flying it
 * @param done ids of the runs with a complete record of the study's build
 * @param failed ids of the runs whose record says they failed, with why
 * @param otherBuild ids of the runs recorded only by another build, with that build
 * @param missing ids of the runs without a record
 * @param runSeconds wall time of the done runs, summed over runs [s]
 */
public record StudyStatus(Manifest manifest, List<String> done, List<String> failed,
        List<String> otherBuild, List<String> missing, double runSeconds) {

    /** Copies the lists. */
    public StudyStatus {
        done = List.copyOf(done);
        failed = List.copyOf(failed);
        otherBuild = List.copyOf(otherBuild);
        missing = List.copyOf(missing);
    }

    /** Returns the status of {@code runs} of the study of {@code manifest} in {@code folders}. */
    public static StudyStatus of(Manifest manifest, List<StudyRun> runs,
            List<RecordFolder> folders) throws IOException {
        List<String> done = new ArrayList<>();
        List<String> failed = new ArrayList<>();
        List<String> other = new ArrayList<>();
        List<String> missing = new ArrayList<>();
        double seconds = 0;
        for (StudyRun run : runs) {
            Optional<RunRecord> ok = Optional.empty();
            Optional<RunRecord> failure = Optional.empty();
            Optional<RunRecord> foreign = Optional.empty();
            for (RecordFolder f : folders) {
                Optional<RunRecord> r = f.read(manifest.scope(), run.id());
                if (r.isEmpty()) {
                    continue;
                }
                if (!r.get().build().equals(manifest.build())) {
                    foreign = foreign.or(() -> r);
                } else if (r.get().status() == RunRecord.Status.DONE) {
                    ok = r;
                    break;
                } else {
                    failure = failure.or(() -> r);
                }
            }
            if (ok.isPresent()) {
                done.add(run.id());
                seconds += ok.get().wallSeconds();
            } else if (failure.isPresent()) {
                failed.add(run.id() + ": " + failure.get().error());
            } else if (foreign.isPresent()) {
                other.add(run.id() + ": build " + foreign.get().build());
            } else {
                missing.add(run.id());
            }
        }
        return new StudyStatus(manifest, done, failed, other, missing, seconds);
    }

    /** Tells whether every run is done. */
    public boolean complete() {
        return failed.isEmpty() && otherBuild.isEmpty() && missing.isEmpty();
    }
}
