package org.mbcap.sim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import org.mbcap.sim.run.ProgressLine;
import org.mbcap.sim.study.Manifest;
import org.mbcap.sim.study.RecordFolder;
import org.mbcap.sim.study.RecordMerge;
import org.mbcap.sim.study.Shard;
import org.mbcap.sim.study.ShardRunner;
import org.mbcap.sim.study.Study;
import org.mbcap.sim.study.StudyException;
import org.mbcap.sim.study.StudyReport;
import org.mbcap.sim.study.StudyRun;

/**
 * Runs a study command the way its {@link StudyOptions} ask: list the runs; fly one shard into
 * the record folder; or fly every run into it and merge, which is the unsharded study: the
 * same records and the same merge as a sharded one, so both give the same bytes.
 */
final class StudyExecution {

    private StudyExecution() {
    }

    /**
     * Executes {@code study} for command {@code name} ("paper", "robustness", "sweep").
     *
     * @param out the record folder and, unsharded, the output folder
     * @param threads runs flown side by side
     * @param checkFailed the exit code when the study's own checks fail
     * @param header printed before anything flies (not for --list)
     */
    static int execute(String name, Study study, StudyOptions options, Path out, int threads,
            int checkFailed, String header, PrintWriter stdout, PrintWriter err) {
        List<StudyRun> runs = study.runs();
        if (options.list()) {
            for (StudyRun r : runs) {
                stdout.println(r.id() + "\t" + r.description());
            }
            return ExitCodes.OK;
        }
        stdout.println(header);
        stdout.flush();
        RecordFolder folder = new RecordFolder(out);
        Manifest mine = Manifest.of(study, runs.size());
        try {
            Optional<Shard> shard = options.shard();
            if (shard.isPresent()) {
                return shard(name, study, runs, shard.get(), folder, mine, threads, stdout,
                        err);
            }
            folder.writeManifest(mine);
            ShardRunner.Outcome o = fly(study, runs, Shard.ALL, folder, threads, err);
            if (!o.failed().isEmpty()) {
                return failed(name, o, out, err);
            }
            StudyReport report = RecordMerge.merge(study, runs, List.of(folder), out);
            stdout.printf(Locale.ROOT, "%d runs (%d flown, %d recorded before), %.0f s of "
                    + "flight in %.1f s of wall time (%.0fx real time).%s Read %s%n",
                    runs.size(), o.flown(), o.recorded(), o.simulatedSeconds(),
                    o.wallSeconds(), o.simulatedSeconds() / Math.max(o.wallSeconds(), 1e-9),
                    report.verdict().map(v -> " " + v + ".").orElse(""),
                    report.report().toAbsolutePath().normalize());
            return report.holds() ? ExitCodes.OK : checkFailed;
        } catch (StudyException e) {
            err.println("mbcap-sim: " + name + ": " + e.getMessage());
            return ExitCodes.INCOMPLETE;
        } catch (IOException e) {
            err.println("mbcap-sim: " + name + ": cannot write " + out + ": " + e);
            return ExitCodes.INTERNAL;
        }
    }

    /**
     * Flies the runs with a {@link ProgressLine} on {@code err}: one live line on a terminal, a
     * plain line every 15 s (and the last) in a file or a pipe.
     */
    private static ShardRunner.Outcome fly(Study study, List<StudyRun> runs, Shard shard,
            RecordFolder folder, int threads, PrintWriter err) throws IOException {
        ProgressLine line = ProgressLine.on(err);
        try {
            return ShardRunner.fly(study, runs, shard, folder, threads, line::show);
        } finally {
            line.end();
        }
    }

    private static int shard(String name, Study study, List<StudyRun> runs, Shard shard,
            RecordFolder folder, Manifest mine, int threads, PrintWriter stdout,
            PrintWriter err) throws StudyException, IOException {
        Optional<Manifest> there = folder.manifest();
        if (there.isPresent() && !there.get().sameAs(mine)) {
            throw new StudyException(folder + " holds the records of `" + there.get().study()
                    .title() + "` flown by build " + there.get().build() + "; this shard is of `"
                    + mine.study().title() + "`, build " + mine.build() + ": give each study "
                    + "and build its own --out");
        }
        if (there.isEmpty()) {
            // Every shard writes the same manifest, so racing shards leave the same file.
            folder.writeManifest(mine);
        }
        ShardRunner.Outcome o = fly(study, runs, shard, folder, threads, err);
        stdout.printf(Locale.ROOT, "shard %s of `%s`: %d of its %d runs; %d flown, %d recorded "
                + "before, %d failed; %.0f s of flight in %.1f s of wall time. Records in %s; "
                + "merge with `mbcap-sim merge %s` once every shard is done%n", shard,
                study.definition().title(), o.owned(), runs.size(), o.flown(), o.recorded(),
                o.failed().size(), o.simulatedSeconds(), o.wallSeconds(), folder.dir()
                        .resolve("records"), folder);
        if (!o.failed().isEmpty()) {
            return failed(name, o, folder.dir(), err);
        }
        return ExitCodes.OK;
    }

    private static int failed(String name, ShardRunner.Outcome o, Path out, PrintWriter err) {
        for (String f : o.failed()) {
            err.println("mbcap-sim: " + name + ": run " + f);
        }
        err.println("mbcap-sim: " + name + ": " + o.failed().size() + " run(s) failed; their "
                + "records in " + out + " say why, and flying again retries only them");
        return ExitCodes.INTERNAL;
    }
}
