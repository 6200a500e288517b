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
import org.mbcap.sim.paper.BrakeFigure;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code mbcap-sim brake-test}: measures how far the virtual copter travels while it stops from
 * each speed, against the preset's brake fit: the paper's Figure 4 (reference Decision 2).
 */
@Command(name = "brake-test", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        header = "Measures stop distance against speed (the paper's Figure 4).",
        description = {"Flies the virtual copter straight at each speed, brakes, and measures "
                + "the distance from the command to standstill. Writes brake-test.csv and "
                + "brake-test.svg with the preset's fit drawn over the measurements.", ""},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:every speed within 20 %% of the fit", "2:bad command line",
            "5:some speed off the fit by more than 20 %%"})
public final class BrakeTestCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Option(names = "--out", paramLabel = "DIR", defaultValue = "mbcap-out/brake-test",
            description = "Output folder (default: ${DEFAULT-VALUE}).")
    private Path out;

    @Option(names = "--preset", paramLabel = "MBCAP-e|MBCAP-i", defaultValue = "MBCAP-e",
            description = "Whose brake fit to compare with (default: ${DEFAULT-VALUE}).")
    private String preset;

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
        MbcapParams params;
        try {
            params = MbcapParams.preset(preset);
        } catch (IllegalArgumentException e) {
            spec.commandLine().getErr().println("mbcap-sim: " + e.getMessage());
            return ExitCodes.USAGE;
        }
        BrakeModel fit = params.brakeModel();
        List<BrakeTest.Result> results = BrakeFigure.measure(fit, step);
        Files.createDirectories(out);
        AtomicFiles.writeString(out.resolve("brake-test.csv"), BrakeTestCsv.toCsv(results),
                false);
        stdout.println("speed (m/s)  measured (m)  fit (m)  error");
        for (BrakeTest.Result r : results) {
            stdout.printf(Locale.ROOT, "%11.1f  %12.2f  %7.2f  %+5.1f %%%n", r.speed(),
                    r.measuredDistance(), r.fitDistance(), 100 * r.relativeError());
        }
        boolean ok = BrakeFigure.worstError(results) <= 0.20;
        AtomicFiles.writeString(out.resolve("brake-test.svg"), BrakeFigure.svg(results, fit,
                params.name()), false);
        stdout.println((ok ? "Every speed from 2 to 15 m/s stops within 20 % of the fit."
                : "Some speeds stop more than 20 % off the fit.") + " Outputs in "
                + out.toAbsolutePath().normalize());
        return ok ? ExitCodes.OK : ExitCodes.CHECK_FAILED;
    }
}
