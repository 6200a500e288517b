package org.mbcap.sim.paper;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.mission.Mission;
import org.mbcap.mission.MissionCommand;
import org.mbcap.mission.MissionFrame;
import org.mbcap.mission.MissionItem;
import org.mbcap.sim.export.PlotPoint;
import org.mbcap.sim.export.PredictionError;
import org.mbcap.sim.export.PredictionErrors;
import org.mbcap.sim.export.SeriesStyle;
import org.mbcap.sim.export.SvgPlot;
import org.mbcap.sim.export.TrackPoint;
import org.mbcap.sim.export.UavTrack;
import org.mbcap.sim.run.RunOptions;
import org.mbcap.sim.run.RunOutputs;
import org.mbcap.sim.scenario.Protocol;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.UavSpec;

/**
 * Figures 7a, 7b and 8 of the paper: how far the predicted positions in the beacons are from
 * where the UAV really was, for one UAV at 15 m/s on two perpendicular segments (§4.4), with
 * MBCAP-i and MBCAP-e.
 */
final class PredictionFigures {

    private static final double SPEED = 15;
    private static final double LEG = 1200;
    /** Distance from the corner and ends beyond which a leg counts as straight flight [m]. */
    private static final double CLEAR_OF_CORNER = 150;

    /**
     * Both protocols' errors against the reported path (as the reference measures them), per
     * beacon and per horizon index; MBCAP-e's against ground truth; the legs' straight spans.
     */
    private record Errors(PredictionErrors i, PredictionErrors e, PredictionErrors eTruth,
            List<double[]> straight) {
    }

    private PredictionFigures() {
    }

    /** Reproduces Figures 7a and 7b. */
    static Section fig7(PaperContext ctx) {
        Errors err = fly(ctx);
        Csv csv = new Csv("protocol,t_s,max_error_m,mean_error_m");
        SvgPlot.Builder max = SvgPlot.builder("Fig. 7a. Maximum predicted location error")
                .xAxis("Flight time", "s").yAxis("Maximum error", "m").yFromZero();
        SvgPlot.Builder mean = SvgPlot.builder("Fig. 7b. Mean predicted location error")
                .xAxis("Flight time", "s").yAxis("Mean error", "m").yFromZero();
        double straightMaxE = 0;
        double straightMaxI = 0;
        for (String p : List.of("mbcap-i", "mbcap-e")) {
            PredictionErrors pe = p.equals("mbcap-i") ? err.i() : err.e();
            List<PlotPoint> mx = new ArrayList<>();
            List<PlotPoint> mn = new ArrayList<>();
            for (PredictionErrors.PerBeacon b : pe.perBeacon()) {
                csv.row(p, b.t(), b.max(), b.mean());
                mx.add(new PlotPoint(b.t(), b.max()));
                mn.add(new PlotPoint(b.t(), b.mean()));
            }
            max.series(p, SeriesStyle.LINE, mx);
            mean.series(p, SeriesStyle.LINE, mn);
            double straight = straightMax(pe, err.straight());
            if (p.equals("mbcap-e")) {
                straightMaxE = straight;
            } else {
                straightMaxI = straight;
            }
        }
        Markdown md = new Markdown().figure("fig7a.svg", "Fig. 7a").figure("fig7b.svg",
                "Fig. 7b");
        double truth = straightMax(err.eTruth(), err.straight());
        double paperMax = ctx.reference().claim("prediction_max_error_constant_speed_15ms_m")
                .asDouble();
        md.bullets(List.of("Largest error of MBCAP-e at constant speed on the straight legs "
                + "(beacons whose whole horizon falls at 15 m/s, more than "
                + (int) CLEAR_OF_CORNER + " m from the corner and the ends), against the "
                + "true path: " + Markdown.num(truth, 2) + " m (the paper: about "
                + paperMax + " m; " + Verdicts.ratio(truth, paperMax) + "). Most of it is "
                + "the telemetry latency: the reported position is 0.1 s old, 1.5 m at 15 m/s, "
                + "and every prediction inherits that lag.",
                "Measured as the reference does, against the reported path (Fig. 7a/7b): "
                + Markdown.num(straightMaxE, 2) + " m for MBCAP-e and "
                + Markdown.num(straightMaxI, 2) + " m for MBCAP-i. On a straight leg at "
                + "constant speed our virtual copter reports exactly the line and speed the "
                + "prediction assumes, so only the reported path's own noise could show here; "
                + "the paper's SITL measured about a metre, which our noise-free copter does "
                + "not reproduce unless a scenario adds GPS error.",
                "As in the paper, the error peaks while accelerating, in the curve and while "
                + "braking to land."));
        return new Section("fig7", "Figure 7. Predicted location error vs flight time",
                md.toString(), Section.files("fig7.csv", csv.toString(), "fig7a.svg",
                        max.build().toSvg(), "fig7b.svg", mean.build().toSvg()));
    }

    /** Reproduces Figure 8. */
    static Section fig8(PaperContext ctx) {
        Errors err = fly(ctx);
        Csv csv = new Csv("protocol,k,horizon_s,mean_error_m,max_error_m,samples");
        SvgPlot.Builder plot = SvgPlot.builder("Fig. 8. Mean predicted location error per "
                + "position in the beacon").xAxis("Predicted position", "index k")
                .yAxis("Mean error", "m").yFromZero();
        for (String p : List.of("mbcap-i", "mbcap-e")) {
            PredictionErrors pe = p.equals("mbcap-i") ? err.i() : err.e();
            List<PlotPoint> pts = new ArrayList<>();
            for (PredictionErrors.PerHorizon h : pe.perHorizon()) {
                csv.row(p, h.k(), h.horizon(), h.mean(), h.max(), h.samples());
                pts.add(new PlotPoint(h.k(), h.mean()));
            }
            plot.series(p, SeriesStyle.LINE_AND_MARKERS, pts);
        }
        Markdown md = new Markdown().figure("fig8.svg", "Fig. 8");
        md.paragraph("The paper: MBCAP-e sends far fewer positions, and predicts them better.");
        return new Section("fig8", "Figure 8. Mean error per predicted position",
                md.toString(), Section.files("fig8.csv", csv.toString(), "fig8.svg",
                        plot.build().toSvg()));
    }

    /**
     * Returns the largest error of the beacons whose whole horizon falls in one of the
     * {@code straight} time spans [from, to] of steady flight on a leg.
     */
    private static double straightMax(PredictionErrors pe, List<double[]> straight) {
        double horizon = pe.perHorizon().isEmpty() ? 0
                : pe.perHorizon().get(pe.perHorizon().size() - 1).horizon();
        double max = 0;
        for (PredictionErrors.PerBeacon b : pe.perBeacon()) {
            for (double[] span : straight) {
                if (b.t() >= span[0] && b.t() + horizon <= span[1]) {
                    max = Math.max(max, b.max());
                }
            }
        }
        return max;
    }

    /**
     * Returns the time spans in which the UAV flies at its planned speed more than {@link
     * #CLEAR_OF_CORNER} from the start, the corner and the end of its legs.
     */
    private static List<double[]> straightSpans(UavTrack track) {
        UtmPoint start = track.plannedPath().get(1);
        UtmPoint corner = track.plannedPath().get(2);
        UtmPoint end = track.plannedPath().get(3);
        List<double[]> spans = new ArrayList<>();
        double from = Double.NaN;
        for (TrackPoint p : track.flown()) {
            UtmPoint q = p.position();
            boolean ok = p.speed() >= 0.99 * SPEED && q.distance2d(start) > CLEAR_OF_CORNER
                    && q.distance2d(corner) > CLEAR_OF_CORNER
                    && q.distance2d(end) > CLEAR_OF_CORNER;
            if (ok && Double.isNaN(from)) {
                from = p.t();
            } else if (!ok && !Double.isNaN(from)) {
                spans.add(new double[] {from, p.t()});
                from = Double.NaN;
            }
        }
        return spans;
    }

    private static Errors fly(PaperContext ctx) {
        List<Scenario> list = List.of(scenario(Protocol.MBCAP_I, ctx.seed()),
                scenario(Protocol.MBCAP_E, ctx.seed()));
        RunOptions all = new RunOptions(1, true, Optional.empty(), Optional.empty(),
                () -> false);
        List<Object[]> out = ctx.runs().map("errors", list, all, r -> {
            UavTrack truth = RunOutputs.tracks(r).get(0);
            UavTrack reported = new UavTrack(truth.id(), truth.label(), truth.plannedSpeed(),
                    truth.plannedPath(), r.uavs().get(0).reportedTrack(), truth.states());
            double hop = r.scenario().params().orElseThrow().hopTime();
            var beacons = r.uavs().get(0).beacons();
            return new Object[] {PredictionError.compute(reported, beacons, hop),
                PredictionError.compute(truth, beacons, hop), straightSpans(truth)};
        });
        @SuppressWarnings("unchecked")
        List<double[]> spans = (List<double[]>) out.get(1)[2];
        return new Errors((PredictionErrors) out.get(0)[0], (PredictionErrors) out.get(1)[0],
                (PredictionErrors) out.get(1)[1], spans);
    }

    private static Scenario scenario(Protocol p, long seed) {
        UtmProjection proj = UtmProjection.forHome(PaperContext.origin());
        UtmPoint o = proj.toUtm(PaperContext.origin());
        GeoPoint a = proj.toGeo(o);
        GeoPoint b = proj.toGeo(new UtmPoint(o.x() + LEG, o.y(), 0));
        GeoPoint c = proj.toGeo(new UtmPoint(o.x() + LEG, o.y() + LEG, 0));
        Mission m = new Mission(List.of(
                MissionItem.of(MissionCommand.TAKEOFF, MissionFrame.GLOBAL_RELATIVE_ALT,
                        new GeoPoint(a.latitudeDeg(), a.longitudeDeg(), 30)),
                MissionItem.of(MissionCommand.WAYPOINT, MissionFrame.GLOBAL_RELATIVE_ALT,
                        new GeoPoint(b.latitudeDeg(), b.longitudeDeg(), 30)),
                MissionItem.of(MissionCommand.WAYPOINT, MissionFrame.GLOBAL_RELATIVE_ALT,
                        new GeoPoint(c.latitudeDeg(), c.longitudeDeg(), 30)),
                MissionItem.of(MissionCommand.LAND, MissionFrame.GLOBAL_RELATIVE_ALT,
                        new GeoPoint(0, 0, 0))));
        return PaperContext.ofUavs("prediction", p, seed, 600, List.of(new UavSpec(1, SPEED, m,
                "inline", 0)));
    }
}
