package org.mbcap.sim.cli;

import java.nio.file.Path;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.Callable;
import org.mbcap.sim.paper.RobustnessStudy;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code mbcap-sim robustness}: MBCAP-e under injected faults (issue 7). */
@Command(name = "robustness", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        header = "Flies scenarios 1-5 under injected faults and checks what must hold.",
        description = {"Faults: independent beacon loss 0-50 %%, bursty (Gilbert-Elliott) loss, "
                + "extra latency and jitter, GPS error up to 5 m, a radio that dies "
                + "mid-encounter, a flight-controller link down for 10 s, a clock jump, a UAV "
                + "without the protocol. Writes DIR/robustness.csv, an SVG per fault and "
                + "DIR/robustness.md with the checks. --shard and merge split the runs over a "
                + "cluster (docs/cluster.md).", ""})
public final class RobustnessCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Option(names = "--out", paramLabel = "DIR", defaultValue = "mbcap-out/robustness",
            description = "Output folder (default: ${DEFAULT-VALUE}).")
    private Path out;

    @Option(names = "--reps", paramLabel = "N", defaultValue = "3",
            description = "Repetitions a cell, seeds seed, seed + 1, ... (default: "
                    + "${DEFAULT-VALUE}).")
    private int reps;

    @Option(names = "--seed", paramLabel = "N", defaultValue = "1",
            description = "First seed (default: ${DEFAULT-VALUE}).")
    private long seed;

    @Option(names = "--threads", paramLabel = "N",
            description = "Parallel runs (default: the number of cores).")
    private Integer threads;

    @Option(names = "--quick", description = "A subset of levels in scenarios 1 and 3. For "
            + "tests; not the full matrix.")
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
        if (reps < 1) {
            spec.commandLine().getErr().println("mbcap-sim: robustness: --reps must be >= 1");
            return ExitCodes.USAGE;
        }
        int n = threads != null ? Math.max(1, threads) : Runtime.getRuntime()
                .availableProcessors();
        String header = String.format(Locale.ROOT, "mbcap-sim robustness: %d repetition(s) "
                + "from seed %d, %d threads%s", reps, seed, n, quick ? ", quick" : "");
        return StudyExecution.execute("robustness", RobustnessStudy.of(reps, seed, quick),
                study, out, n, ExitCodes.CHECK_FAILED, header, spec.commandLine().getOut(),
                spec.commandLine().getErr());
    }
}
