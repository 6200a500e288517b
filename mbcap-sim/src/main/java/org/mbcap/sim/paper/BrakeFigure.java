package org.mbcap.sim.paper;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.ArrayList;
import java.util.List;
import org.mbcap.protocol.BrakeModel;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.sim.copter.BrakeTest;
import org.mbcap.sim.copter.BrakeTestCsv;
import org.mbcap.sim.copter.VehicleProfile;
import org.mbcap.sim.export.PlotPoint;
import org.mbcap.sim.export.SeriesStyle;
import org.mbcap.sim.export.SvgPlot;

/**
 * Figure 4 of the paper: the distance the virtual copter travels while it stops, measured as
 * the paper measured it, with the MBCAP-e preset's brake fit and a fit of the copter's own drawn
 * over it. The copter stops like ArduCopter (docs/copter-test), not like the fit: the fit is
 * the protocol's parameter (reference Decision 2 as revised).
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

    /** Measures the stop distances of a {@code profile} copter at physics step {@code dt}. */
    public static List<BrakeTest.Result> measure(VehicleProfile profile, BrakeModel fit,
            double dt) {
        return BrakeTest.run(profile, profile.defaults(), fit, speeds(), dt);
    }

    /** Draws Figure 4: the measurements as markers, the preset's and our own fit as lines. */
    public static String svg(List<BrakeTest.Result> results, BrakeModel fit, String name,
            BrakeModel own, VehicleProfile profile) {
        List<PlotPoint> measured = new ArrayList<>();
        List<PlotPoint> fitted = new ArrayList<>();
        List<PlotPoint> ours = new ArrayList<>();
        for (BrakeTest.Result r : results) {
            measured.add(new PlotPoint(r.speed(), r.measuredDistance()));
        }
        for (double v = 0; v <= 15.0001; v += 0.1) {
            fitted.add(new PlotPoint(v, fit.stoppingDistance(v)));
            ours.add(new PlotPoint(v, own.stoppingDistance(v)));
        }
        return SvgPlot.builder("Fig. 4. Brake distance vs flight speed (" + profile.name()
                + ", BRAKE)").xAxis("Flight speed", "m/s").yAxis("Brake distance", "m")
                .yFromZero()
                .series("Measured distance (" + profile.name() + ")", SeriesStyle.MARKERS,
                        measured)
                .series(name + " fit (the protocol's parameter)", SeriesStyle.LINE, fitted)
                .series("Fit of the measurements (brake-test --write-fit)", SeriesStyle.LINE,
                        ours).build().toSvg();
    }

    /** Returns the largest |relative error| from 2 to 15 m/s. */
    public static double worstError(List<BrakeTest.Result> results) {
        return results.stream().filter(r -> r.speed() >= 2)
                .mapToDouble(r -> Math.abs(r.relativeError())).max().orElse(Double.NaN);
    }

    /** Returns the mean relative error from 2 to 15 m/s (signed). */
    public static double meanError(List<BrakeTest.Result> results) {
        return results.stream().filter(r -> r.speed() >= 2)
                .mapToDouble(BrakeTest.Result::relativeError).average().orElse(Double.NaN);
    }

    /**
     * Returns {@code {"brakeModel": ...}}: a scenario's {@code params} overrides that make the
     * protocol predict with {@code fit}.
     */
    public static ObjectNode paramsOverride(BrakeModel fit) {
        ObjectMapper mapper = new ObjectMapper();
        ObjectNode o = mapper.createObjectNode();
        o.set("brakeModel", mapper.valueToTree(fit));
        return o;
    }

    /** What the run of Figure 4 keeps: the stops measured. */
    record Measured(List<BrakeTest.Result> results) {
    }

    /** Returns the run of Figure 4: the brake test, one run though it flies no fleet. */
    static List<PaperRun<Measured>> runs(PaperContext ctx) {
        return List.of(new PaperRun<>("brake-test.mbcap-e", "the virtual copter's BRAKE stops "
                + "at 1-15 m/s against MBCAP-e's brake fit", Measured.class,
                () -> new PaperRun.Kept<>(new Measured(measure(PaperContext.PROFILE,
                        MbcapParams.MBCAP_E.brakeModel(), 0.05)), 0)));
    }

    /** Reproduces Figure 4 for the paper report, on the paper's profile. */
    static Section fig4(PaperContext ctx) {
        MbcapParams e = MbcapParams.MBCAP_E;
        VehicleProfile profile = PaperContext.PROFILE;
        List<BrakeTest.Result> results = ctx.results(runs(ctx)).get(0).results();
        BrakeModel own = BrakeTest.fit(results);
        double worst = worstError(results);
        double mean = meanError(results);
        BrakeTest.Result at10 = results.stream().min(java.util.Comparator.comparingDouble(
                r -> Math.abs(r.speed() - 10))).orElseThrow();
        Markdown md = new Markdown().figure("fig4.svg", "Fig. 4");
        md.bullets(List.of("The " + profile.name() + " copter's BRAKE stop, measured as the "
                + "paper's Fig. 4 did, against MBCAP-e's brake fit: " + Markdown.num(100 * mean, 1)
                + " % on average and at most " + Markdown.num(100 * worst, 1) + " % off between "
                + "2 and 15 m/s (from 10 m/s: " + Markdown.num(at10.measuredDistance(), 1)
                + " m, the fit " + Markdown.num(at10.fitDistance(), 1) + " m).",
                "The copter stops as ArduCopter 3.5.7 does (docs/copter-test), not as the fit "
                + "says: the fit is MBCAP-e's parameter, the reference's LOITER-era fit behind "
                + "the paper's 12-17 predicted points and 328-448-byte beacons (reference "
                + "Decision 2 as revised). `brake-test --write-fit` writes the line drawn as "
                + "\"Fit of the measurements\" as a scenario's `params` for runs that want the "
                + "protocol to predict with the copter's own stop."));
        return new Section("fig4", "Figure 4. Brake distance vs flight speed", md.toString(),
                Section.files("fig4.csv", BrakeTestCsv.toCsv(results), "fig4.svg",
                        svg(results, e.brakeModel(), e.name(), own, profile)));
    }
}
