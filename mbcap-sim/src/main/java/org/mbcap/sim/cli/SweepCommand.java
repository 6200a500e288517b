package org.mbcap.sim.cli;

import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.mbcap.sim.scenario.ScenarioException;
import org.mbcap.sim.sweep.Sweep;
import org.mbcap.sim.sweep.SweepStudy;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code mbcap-sim sweep SWEEP.json}: a scenario flown over a grid of overrides and seeds. */
@Command(name = "sweep", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        header = "Flies a scenario over a grid of overrides and seeds (a parameter sweep).",
        description = {"SWEEP.json names a scenario and a grid: scenario fields (protocol, "
                + "params.riskDistance, channel, faults.beaconLoss, randomFleet.uavs, "
                + "uavs.1.speed, ...) and the values each takes, and the seeds "
                + "(scenarios/README.md, \"Sweeps\"). Every grid point flies with every seed "
                + "in fast time; DIR/sweep.csv has a row a run, DIR/sweep.md a row a grid "
                + "point, DIR/sweep.svg the smallest separation. --shard and merge split it "
                + "over a cluster (docs/cluster.md).", ""})
public final class SweepCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(index = "0", paramLabel = "SWEEP.json", description = "The sweep file.")
    private Path file;

    @Option(names = "--out", paramLabel = "DIR", description = "Output and record folder "
            + "(default: mbcap-out/NAME, the sweep's name).")
    private Path out;

    @Option(names = "--threads", paramLabel = "N",
            description = "Parallel runs (default: the number of cores).")
    private Integer threads;

    @Mixin
    private StudyOptions study;

    @Override
    public Integer call() {
        SweepStudy s;
        try {
            s = SweepStudy.load(file);
        } catch (ScenarioException e) {
            spec.commandLine().getErr().println("mbcap-sim: sweep: " + e.getMessage());
            return ExitCodes.BAD_INPUT;
        }
        Sweep w = s.sweep();
        int n = threads != null ? Math.max(1, threads) : Runtime.getRuntime()
                .availableProcessors();
        Path dir = out != null ? out : Path.of("mbcap-out", w.name());
        String header = String.format(Locale.ROOT, "mbcap-sim sweep %s: %d grid point(s) x %d "
                + "seed(s), %d threads", w.name(), w.points().size(), w.seeds().size(), n);
        return StudyExecution.execute("sweep", s, study, dir, n, ExitCodes.CHECK_FAILED, header,
                spec.commandLine().getOut(), spec.commandLine().getErr());
    }
}
