package org.mbcap.sim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.mbcap.protocol.BrakeModel;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.sim.copter.BrakeTest;
import org.mbcap.sim.copter.BrakeTestCsv;
import org.mbcap.sim.copter.CopterConfig;
import org.mbcap.sim.export.PlotPoint;
import org.mbcap.sim.export.SeriesStyle;
import org.mbcap.sim.export.SvgPlot;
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
        PrintWriter stdout = spec.commandLine().getOut();
        MbcapParams params;
        try {
            params = MbcapParams.preset(preset);
        } catch (IllegalArgumentException e) {
            spec.commandLine().getErr().println("mbcap-sim: " + e.getMessage());
            return ExitCodes.USAGE;
        }
        BrakeModel fit = params.brakeModel();
        List<Double> speeds = new ArrayList<>();
        for (double v = 1; v <= 15.0001; v += 0.5) {
            speeds.add(v);
        }
        List<BrakeTest.Result> results = BrakeTest.run(CopterConfig.ARDUCOPTER_DEFAULTS, fit,
                speeds, step);
        Files.createDirectories(out);
        Files.writeString(out.resolve("brake-test.csv"), BrakeTestCsv.toCsv(results));
        List<PlotPoint> measured = new ArrayList<>();
        List<PlotPoint> fitted = new ArrayList<>();
        boolean ok = true;
        stdout.println("speed (m/s)  measured (m)  fit (m)  error");
        for (BrakeTest.Result r : results) {
            measured.add(new PlotPoint(r.speed(), r.measuredDistance()));
            stdout.printf(Locale.ROOT, "%11.1f  %12.2f  %7.2f  %+5.1f %%%n", r.speed(),
                    r.measuredDistance(), r.fitDistance(), 100 * r.relativeError());
            if (r.speed() >= 2 && Math.abs(r.relativeError()) > 0.20) {
                ok = false;
            }
        }
        for (double v = 0; v <= 15.0001; v += 0.1) {
            fitted.add(new PlotPoint(v, fit.stoppingDistance(v)));
        }
        SvgPlot plot = SvgPlot.builder("Brake distance vs flight speed (" + params.name()
                + " fit)").xAxis("Flight speed", "m/s").yAxis("Brake distance", "m").yFromZero()
                .series("Measured distance", SeriesStyle.MARKERS, measured)
                .series("Fitted curve", SeriesStyle.LINE, fitted).build();
        Files.writeString(out.resolve("brake-test.svg"), plot.toSvg());
        stdout.println((ok ? "Every speed from 2 to 15 m/s stops within 20 % of the fit."
                : "Some speeds stop more than 20 % off the fit.") + " Outputs in "
                + out.toAbsolutePath().normalize());
        return ok ? ExitCodes.OK : ExitCodes.CHECK_FAILED;
    }
}
