package org.mbcap.sim.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.Callable;
import org.mbcap.sim.paper.PaperCatalogue;
import org.mbcap.sim.paper.PaperStudy;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code mbcap-sim paper <what>}: reproduces the paper's Section 5 next to its numbers. */
@Command(name = "paper", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        header = "Reproduces the paper's tables and figures (Section 5) beside its numbers.",
        description = {"WHAT is table1, table2, table4, table5, fig4, fig5 (fig5a, fig5b), "
                + "fig6, fig7, fig8, fig16, fig17, fig18, fig19 or all. Each writes its CSV "
                + "and SVG files and its section of DIR/paper.md, where the paper's numbers "
                + "stand beside ours with a verdict per row; DIR/index.html shows every section "
                + "on one page. Independent runs fly in parallel on all cores; --shard and "
                + "merge split them over a cluster (docs/cluster.md).", ""})
public final class PaperCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(arity = "1..*", paramLabel = "WHAT", description = "What to reproduce.")
    private List<String> what;

    @Option(names = "--out", paramLabel = "DIR", defaultValue = "mbcap-out/paper",
            description = "Output folder (default: ${DEFAULT-VALUE}).")
    private Path out;

    @Option(names = "--reps", paramLabel = "N",
            description = "Repetitions with different seeds, of every experiment (default: "
                    + "3 of the two-UAV experiments, 12 random fleets per size, the paper's).")
    private Integer reps;

    @Option(names = "--seed", paramLabel = "N", defaultValue = "1",
            description = "First seed; repetition r uses seed + r (default: ${DEFAULT-VALUE}).")
    private long seed;

    @Option(names = "--threads", paramLabel = "N",
            description = "Parallel runs (default: the number of cores).")
    private Integer threads;

    @Option(names = "--quick", description = "A reduced variant: random missions of 12 "
            + "waypoints, three speeds per figure. For tests; not the paper's numbers.")
    private boolean quick;

    @Mixin
    private StudyOptions study;

    @Override
    public Integer call() {
        Optional<String> unwritable = OutputFolder.prepare(out);
        if (unwritable.isPresent()) {
            spec.commandLine().getErr().println("mbcap-sim: " + unwritable.get());
            return ExitCodes.UNAVAILABLE;
        }
        PrintWriter stdout = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        List<String> keys = new ArrayList<>();
        for (String w : what) {
            List<String> k = PaperCatalogue.resolve(w);
            if (k.isEmpty()) {
                err.println("mbcap-sim: paper: unknown '" + w + "'; use table1, table2, "
                        + "table4, table5, fig4, fig5, fig5a, fig5b, fig6, fig7, fig8, fig16, "
                        + "fig17, fig18, fig19 or all");
                return ExitCodes.USAGE;
            }
            k.stream().filter(x -> !keys.contains(x)).forEach(keys::add);
        }
        if (reps != null && reps < 1) {
            err.println("mbcap-sim: paper: --reps must be >= 1");
            return ExitCodes.USAGE;
        }
        int pairReps = reps != null ? reps : PaperStudy.DEFAULT_REPS;
        int fleetReps = reps != null ? reps : PaperStudy.PAPER_FLEET_REPS;
        int n = Math.max(1, threads != null ? threads : Runtime.getRuntime()
                .availableProcessors());
        String header = String.format(Locale.ROOT, "mbcap-sim paper %s: %d repetition(s) of "
                + "the two-UAV experiments and %d random fleet(s) per size from seed %d, %d "
                + "threads%s", String.join(" ", keys), pairReps, fleetReps, seed, n,
                quick ? ", quick" : "");
        return StudyExecution.execute("paper", PaperStudy.of(keys, pairReps, fleetReps, seed,
                quick), study, out, n, ExitCodes.CHECK_FAILED, header, stdout, err);
    }
}
