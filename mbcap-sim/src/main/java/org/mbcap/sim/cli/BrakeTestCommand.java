package org.mbcap.sim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.Callable;
import org.mbcap.log.AtomicFiles;
import org.mbcap.protocol.BrakeModel;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.sim.copter.BrakeTest;
import org.mbcap.sim.copter.BrakeTestCsv;
import org.mbcap.sim.copter.VehicleProfile;
import org.mbcap.sim.paper.BrakeFigure;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code mbcap-sim brake-test}: measures how far the virtual copter travels while it stops from
 * each speed, as the paper's Figure 4 did, against the preset's brake fit, and can write a fit
 * of its own (reference Decision 2 as revised).
 */
@Command(name = "brake-test", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        header = "Measures stop distance against speed (the paper's Figure 4).",
        description = {"Flies the virtual copter of --profile straight at each speed, brakes, "
                + "and measures the distance from the command to standstill. Writes "
                + "brake-test.csv and brake-test.svg with the preset's fit and a least-squares "
                + "fit of the measurements drawn over them; --write-fit FILE writes that fit as "
                + "a scenario's params ({\"brakeModel\": ...}) so the protocol predicts with the "
                + "copter's own stop. The copter is not calibrated to the preset's fit: the fit "
                + "is the protocol's parameter, the copter stops like ArduCopter.", ""})
public final class BrakeTestCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Option(names = "--out", paramLabel = "DIR", defaultValue = "mbcap-out/brake-test",
            description = "Output folder (default: ${DEFAULT-VALUE}).")
    private Path out;

    @Option(names = "--preset", paramLabel = "MBCAP-e|MBCAP-i", defaultValue = "MBCAP-e",
            description = "Whose brake fit to compare with (default: ${DEFAULT-VALUE}).")
    private String preset;

    @Option(names = "--profile", paramLabel = "NAME", defaultValue = "arducopter-3.5",
            description = "Vehicle profile: arducopter-3.5 or arducopter-4 (default: "
                    + "${DEFAULT-VALUE}).")
    private String profileName;

    @Option(names = "--write-fit", paramLabel = "FILE",
            description = "Also write the fit of the measurements as {\"brakeModel\": ...}.")
    private Path writeFit;

    @Option(names = "--step", paramLabel = "SECONDS", defaultValue = "0.05",
            description = "Physics step (default: ${DEFAULT-VALUE} s).")
    private double step;

    @Override
    public Integer call() throws IOException {
        Optional<String> unwritable = OutputFolder.prepare(out);
        if (unwritable.isPresent()) {
            spec.commandLine().getErr().println("mbcap-sim: " + unwritable.get());
            return ExitCodes.UNAVAILABLE;
        }
        PrintWriter stdout = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        MbcapParams params;
        try {
            params = MbcapParams.preset(preset);
        } catch (IllegalArgumentException e) {
            err.println("mbcap-sim: " + e.getMessage());
            return ExitCodes.USAGE;
        }
        Optional<VehicleProfile> profile = VehicleProfile.byName(profileName);
        if (profile.isEmpty()) {
            err.println("mbcap-sim: brake-test: unknown profile '" + profileName + "'; use "
                    + VehicleProfile.names());
            return ExitCodes.USAGE;
        }
        if (!(step > 0 && step <= 0.1)) {
            err.println("mbcap-sim: brake-test: --step must be within 0-0.1 s, was " + step);
            return ExitCodes.USAGE;
        }
        BrakeModel fit = params.brakeModel();
        List<BrakeTest.Result> results = BrakeFigure.measure(profile.get(), fit, step);
        BrakeModel own = BrakeTest.fit(results);
        Files.createDirectories(out);
        AtomicFiles.writeString(out.resolve("brake-test.csv"), BrakeTestCsv.toCsv(results),
                false);
        stdout.println("speed (m/s)  measured (m)  " + params.name() + " fit (m)  difference");
        for (BrakeTest.Result r : results) {
            stdout.printf(Locale.ROOT, "%11.1f  %12.2f  %12.2f  %+9.1f %%%n", r.speed(),
                    r.measuredDistance(), r.fitDistance(), 100 * r.relativeError());
        }
        AtomicFiles.writeString(out.resolve("brake-test.svg"), BrakeFigure.svg(results, fit,
                params.name(), own, profile.get()), false);
        stdout.printf(Locale.ROOT, "%s stops %+.1f %% off %s's fit on average (at most %.1f %%)"
                + " between 2 and 15 m/s. Outputs in %s%n", profile.get().name(),
                100 * BrakeFigure.meanError(results), params.name(),
                100 * BrakeFigure.worstError(results), out.toAbsolutePath().normalize());
        if (writeFit != null) {
            Path parent = writeFit.toAbsolutePath().getParent();
            if (parent != null) {
                Files.createDirectories(parent);
            }
            Files.writeString(writeFit, BrakeFigure.paramsOverride(own).toPrettyString() + "\n");
            stdout.println("Fit of the measurements written to " + writeFit
                    + " (use it as a scenario's \"params\").");
        }
        return ExitCodes.OK;
    }
}
