package org.mbcap.sim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.mbcap.sim.scenario.ScenarioException;
import org.mbcap.sim.study.Manifest;
import org.mbcap.sim.study.RecordFolder;
import org.mbcap.sim.study.RecordMerge;
import org.mbcap.sim.study.Study;
import org.mbcap.sim.study.StudyException;
import org.mbcap.sim.study.StudyStatus;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code mbcap-sim status DIR...}: how far a sharded study is. */
@Command(name = "status", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        header = "Says how many runs of a sharded study are done, missing or failed, and which.",
        description = {"Each DIR is the --out of shards of one study. Prints a summary line, "
                + "then a line for each run that failed (and why), that has only records of "
                + "another build than the study's, or that has no record.", ""})
public final class StatusCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(arity = "1..*", paramLabel = "DIR", description = "Record folders of the "
            + "study's shards.")
    private List<Path> dirs;

    @Override
    public Integer call() {
        PrintWriter stdout = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        List<RecordFolder> folders = dirs.stream().map(RecordFolder::new).toList();
        try {
            Manifest m = RecordMerge.manifest(folders);
            Study study = StudyCatalogue.rebuild(m);
            StudyStatus s = StudyStatus.of(m, study.runs(), folders);
            int total = s.done().size() + s.failed().size() + s.otherBuild().size()
                    + s.missing().size();
            stdout.printf(Locale.ROOT, "`%s` (build %s): %d runs: %d done, %d missing, %d "
                    + "failed, %d of another build; %.1f s of run time recorded%n",
                    m.study().title(), m.build(), total, s.done().size(), s.missing().size(),
                    s.failed().size(), s.otherBuild().size(), s.runSeconds());
            s.failed().forEach(f -> stdout.println("failed: " + f));
            s.otherBuild().forEach(f -> stdout.println("other build: " + f));
            s.missing().forEach(f -> stdout.println("missing: " + f));
            return s.complete() ? ExitCodes.OK : ExitCodes.INCOMPLETE;
        } catch (StudyException e) {
            err.println("mbcap-sim: status: " + e.getMessage());
            return ExitCodes.INCOMPLETE;
        } catch (ScenarioException e) {
            err.println("mbcap-sim: status: " + e.getMessage());
            return ExitCodes.BAD_INPUT;
        } catch (IOException e) {
            err.println("mbcap-sim: status: cannot read: " + e);
            return ExitCodes.INTERNAL;
        }
    }
}
