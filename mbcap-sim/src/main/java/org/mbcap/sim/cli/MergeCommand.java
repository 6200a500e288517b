package org.mbcap.sim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.mbcap.sim.scenario.ScenarioException;
import org.mbcap.sim.study.Manifest;
import org.mbcap.sim.study.RecordFolder;
import org.mbcap.sim.study.RecordMerge;
import org.mbcap.sim.study.Study;
import org.mbcap.sim.study.StudyException;
import org.mbcap.sim.study.StudyReport;
import org.mbcap.sim.study.StudyRun;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code mbcap-sim merge DIR...}: a sharded study's outputs, made from its records. */
@Command(name = "merge", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        header = "Builds a sharded study's tables, CSVs, SVGs and reports from its records.",
        description = {"Each DIR is the --out of shards of one study (paper, robustness, sweep "
                + "... --shard K/N): its study.json names the study, records/ holds a record "
                + "a run. The outputs are the bytes the unsharded study writes. It refuses, "
                + "writing nothing, while a run has no complete record, or when the records "
                + "come from different builds or from another build than this one.", ""})
public final class MergeCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(arity = "1..*", paramLabel = "DIR", description = "Record folders of the "
            + "study's shards.")
    private List<Path> dirs;

    @Option(names = "--out", paramLabel = "DIR", description = "Where the outputs go "
            + "(default: the first DIR).")
    private Path out;

    @Override
    public Integer call() {
        PrintWriter stdout = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        List<RecordFolder> folders = dirs.stream().map(RecordFolder::new).toList();
        Path target = out != null ? out : dirs.get(0);
        try {
            Manifest m = RecordMerge.manifest(folders);
            Study study = StudyCatalogue.rebuild(m);
            List<StudyRun> runs = study.runs();
            StudyReport r = RecordMerge.merge(study, runs, folders, target);
            stdout.printf("merged the %d runs of `%s` (build %s).%s Read %s%n", runs.size(),
                    m.study().title(), m.build(), r.verdict().map(v -> " " + v + ".")
                            .orElse(""), r.report().toAbsolutePath().normalize());
            return r.holds() ? ExitCodes.OK : ExitCodes.CHECK_FAILED;
        } catch (StudyException e) {
            err.println("mbcap-sim: merge: " + e.getMessage());
            return ExitCodes.INCOMPLETE;
        } catch (ScenarioException e) {
            err.println("mbcap-sim: merge: " + e.getMessage());
            return ExitCodes.BAD_INPUT;
        } catch (IOException e) {
            err.println("mbcap-sim: merge: cannot read or write: " + e);
            return ExitCodes.INTERNAL;
        }
    }
}
