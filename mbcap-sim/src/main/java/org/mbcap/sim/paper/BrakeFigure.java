package org.mbcap.sim.paper;

import java.util.ArrayList;
import java.util.List;
import org.mbcap.protocol.BrakeModel;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.sim.copter.BrakeTest;
import org.mbcap.sim.copter.BrakeTestCsv;
import org.mbcap.sim.copter.CopterConfig;
import org.mbcap.sim.export.PlotPoint;
import org.mbcap.sim.export.SeriesStyle;
import org.mbcap.sim.export.SvgPlot;

/**
 * Figure 4 of the paper: the distance the virtual copter travels while it stops, against the
 * preset's brake fit (reference Decision 2: the fit must match how the copter stops).
 */
public final class BrakeFigure {

    /** The speeds measured, 1 to 15 m/s every 0.5 m/s. */
    public static List<Double> speeds() {
        List<Double> speeds = new ArrayList<>();
        for (double v = 1; v <= 15.0001; v += 0.5) {
            speeds.add(v);
        }
        return speeds;
    }

    private BrakeFigure() {
    }

    /** Measures the stop distances of the default copter at physics step {@code dt}. */
    public static List<BrakeTest.Result> measure(BrakeModel fit, double dt) {
        return BrakeTest.run(CopterConfig.ARDUCOPTER_DEFAULTS, fit, speeds(), dt);
    }

    /** Draws Figure 4: the measurements as markers, the fit as a line. */
    public static String svg(List<BrakeTest.Result> results, BrakeModel fit, String name) {
        List<PlotPoint> measured = new ArrayList<>();
        List<PlotPoint> fitted = new ArrayList<>();
        for (BrakeTest.Result r : results) {
            measured.add(new PlotPoint(r.speed(), r.measuredDistance()));
        }
        for (double v = 0; v <= 15.0001; v += 0.1) {
            fitted.add(new PlotPoint(v, fit.stoppingDistance(v)));
        }
        return SvgPlot.builder("Fig. 4. Brake distance vs flight speed (" + name + " fit)")
                .xAxis("Flight speed", "m/s").yAxis("Brake distance", "m").yFromZero()
                .series("Measured distance", SeriesStyle.MARKERS, measured)
                .series("Fitted curve", SeriesStyle.LINE, fitted).build().toSvg();
    }

    /** Returns the largest |relative error| from 2 to 15 m/s. */
    public static double worstError(List<BrakeTest.Result> results) {
        return results.stream().filter(r -> r.speed() >= 2)
                .mapToDouble(r -> Math.abs(r.relativeError())).max().orElse(Double.NaN);
    }

    /** What the run of Figure 4 keeps: the stops measured. */
    record Measured(List<BrakeTest.Result> results) {
    }

    /** Returns the run of Figure 4: the brake test, one run though it flies no fleet. */
    static List<PaperRun<Measured>> runs(PaperContext ctx) {
        return List.of(new PaperRun<>("brake-test.mbcap-e", "the virtual copter's BRAKE stops "
                + "at 1-15 m/s against MBCAP-e's brake fit", Measured.class,
                () -> new PaperRun.Kept<>(new Measured(measure(MbcapParams.MBCAP_E.brakeModel(),
                        0.05)), 0)));
    }

    /** Reproduces Figure 4 for the paper report. */
    static Section fig4(PaperContext ctx) {
        MbcapParams e = MbcapParams.MBCAP_E;
        List<BrakeTest.Result> results = ctx.results(runs(ctx)).get(0).results();
        double worst = worstError(results);
        Markdown md = new Markdown().figure("fig4.svg", "Fig. 4");
        md.bullets(List.of("Largest deviation of the virtual copter's BRAKE stop from MBCAP-e's "
                + "fit between 2 and 15 m/s: " + Markdown.num(100 * worst, 1) + " % (the "
                + "target: within 20 %)", "The fit is the reference's LOITER-era fit, the one "
                + "behind the paper's 12-17 predicted points and 328-448-byte beacons; the "
                + "copter's stop law was calibrated to it (reference Decision 2)."));
        return new Section("fig4", "Figure 4. Brake distance vs flight speed", md.toString(),
                Section.files("fig4.csv", BrakeTestCsv.toCsv(results), "fig4.svg",
                        svg(results, e.brakeModel(), e.name())));
    }
}
