package org.mbcap.sim.cli;

import java.nio.file.Path;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.Callable;
import org.mbcap.sim.paper.SafetyStudy;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code mbcap-sim safety}: the safety study of issue 20. */
@Command(name = "safety", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        header = "Flies none, MBCAP-e, MBCAP-i and MBCAP-e+ where the paper did not and "
                + "classifies every hard collision.",
        description = {"Parts: 100-UAV random fleets (seeds 1001 on), 200 UAVs on 5 x 5 and "
                + "10 x 10 km (seeds 2001 on), three- and four-UAV convergences (headings, "
                + "arrivals spread over 0-20 s, every id order), a third UAV parked on the "
                + "overtaking path, GPS bias 1-5 m on the paper's scenarios 1-5, a crossing "
                + "grid of 10-200 UAVs. Writes DIR/safety.md (a table a part, the causes of "
                + "the hard collisions, the targets for MBCAP-e+), safety.csv, "
                + "safety-causes.csv and safety.svg. --shard and merge split the runs over a "
                + "cluster (docs/cluster.md); docs/safety.md gives the sizes and wall times.",
            ""})
public final class SafetyCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Option(names = "--out", paramLabel = "DIR", defaultValue = "mbcap-out/safety",
            description = "Output folder (default: ${DEFAULT-VALUE}).")
    private Path out;

    @Option(names = "--fleet-seeds", paramLabel = "N", defaultValue = "16",
            description = "100-UAV random fleets, at least 16 (default: ${DEFAULT-VALUE}).")
    private int fleetSeeds;

    @Option(names = "--big-fleet-seeds", paramLabel = "N", defaultValue = "4",
            description = "200-UAV fleets on each area (default: ${DEFAULT-VALUE}; "
                    + "docs/safety.md gives each part's cost).")
    private int bigFleetSeeds;

    @Option(names = "--gps-seeds", paramLabel = "N", defaultValue = "3",
            description = "Seeds of each paper scenario at each GPS bias (default: "
                    + "${DEFAULT-VALUE}).")
    private int gpsSeeds;

    @Option(names = "--threads", paramLabel = "N",
            description = "Parallel runs (default: the number of cores).")
    private Integer threads;

    @Option(names = "--quick", description = "Small fleets and one case a part (about 10 s). "
            + "For tests; not the study's figures.")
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
        SafetyStudy s;
        try {
            s = quick ? SafetyStudy.of(1, 1, 1, true)
                    : SafetyStudy.of(fleetSeeds, bigFleetSeeds, gpsSeeds, false);
        } catch (IllegalArgumentException e) {
            spec.commandLine().getErr().println("mbcap-sim: safety: " + e.getMessage());
            return ExitCodes.USAGE;
        }
        int n = threads != null ? Math.max(1, threads) : Runtime.getRuntime()
                .availableProcessors();
        String header = String.format(Locale.ROOT, "mbcap-sim %s: %d runs, %d threads",
                s.definition().title(), s.runs().size(), n);
        return StudyExecution.execute("safety", s, study, out, n, ExitCodes.CHECK_FAILED, header,
                spec.commandLine().getOut(), spec.commandLine().getErr());
    }
}
