package org.mbcap.sim.paper;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.mission.Mission;
import org.mbcap.mission.MissionCommand;
import org.mbcap.mission.MissionFrame;
import org.mbcap.mission.MissionItem;
import org.mbcap.sim.export.PlotPoint;
import org.mbcap.sim.export.SeriesStyle;
import org.mbcap.sim.export.StateSpan;
import org.mbcap.sim.export.SvgPlot;
import org.mbcap.sim.export.TrackPoint;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.run.RunOptions;
import org.mbcap.sim.run.SimulationResult;
import org.mbcap.sim.scenario.Protocol;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.UavSpec;

/**
 * Figures 5a, 5b and 6 of the paper: how far apart two UAVs are once both have stopped for a
 * risk, face to face and in a takeover, as the speeds vary, with MBCAP-i and MBCAP-e.
 */
final class EncounterFigures {

    private static final List<Protocol> PROTOCOLS = List.of(Protocol.MBCAP_I, Protocol.MBCAP_E);
    private static final double ALTITUDE = 30;

    /** One encounter to fly: UAV 1's and UAV 2's speeds, face to face or a takeover. */
    private record Encounter(Protocol protocol, double v1, double v2, boolean takeover) {
    }

    private EncounterFigures() {
    }

    /** Reproduces Figure 5a: face to face, both UAVs at the same speed. */
    static Section fig5a(PaperContext ctx) {
        List<Encounter> list = new ArrayList<>();
        for (Protocol p : PROTOCOLS) {
            for (double v : speeds(ctx, 1, 15)) {
                list.add(new Encounter(p, v, v, false));
            }
        }
        double[] d = fly(ctx, list);
        Csv csv = new Csv("protocol,speed_ms,stop_distance_m");
        SvgPlot.Builder plot = SvgPlot.builder("Fig. 5a. Distance between UAVs after stopping, "
                + "face to face, same speed").xAxis("Speed of both UAVs", "m/s")
                .yAxis("Stop distance UAV-UAV", "m").yFromZero();
        List<String> checks = new ArrayList<>();
        for (Protocol p : PROTOCOLS) {
            List<PlotPoint> pts = new ArrayList<>();
            for (int k = 0; k < list.size(); k++) {
                Encounter e = list.get(k);
                if (e.protocol() == p) {
                    csv.row(p.label(), e.v1(), d[k]);
                    pts.add(new PlotPoint(e.v1(), d[k]));
                }
            }
            plot.series(p.label(), SeriesStyle.LINE_AND_MARKERS, pts);
        }
        checks.add(closer(list, d) + " speeds where MBCAP-e stops the UAVs closer than MBCAP-i, "
                + "of " + list.size() / 2 + " (the paper: all)");
        double e = trend(list, d, Protocol.MBCAP_E);
        double i = trend(list, d, Protocol.MBCAP_I);
        checks.add("MBCAP-e's stop distance " + (e > 0.9 ? "grows" : "**does not grow**")
                + " with speed (correlation " + Markdown.num(e, 2) + "; the paper: grows)");
        checks.add("MBCAP-i's grows too (correlation " + Markdown.num(i, 2) + "), where the "
                + "paper says it grows as the speed goes down: our MBCAP-i predicts the "
                + "reference's fixed 50 points (25 s) at every speed (reference Decision 1), "
                + "so two UAVs closing at 2v detect each other about 2v x 25 s apart. The "
                + "paper's MBCAP-i must have covered a distance that did not grow with speed "
                + "(its static 90 m reaction distance); the source does not say how.");
        Markdown md = new Markdown().figure("fig5a.svg", "Fig. 5a").bullets(checks);
        return new Section("fig5a", "Figure 5a. Stop distance, face to face", md.toString(),
                Section.files("fig5a.csv", csv.toString(), "fig5a.svg", plot.build().toSvg()));
    }

    /** Reproduces Figure 5b: face to face, UAV 2 at 5, 10 or 15 m/s, UAV 1 at any speed. */
    static Section fig5b(PaperContext ctx) {
        return varied(ctx, "fig5b", false, "Fig. 5b. Stop distance, face to face, different "
                + "speeds");
    }

    /** Reproduces Figure 6: a takeover, UAV 2 faster from behind. */
    static Section fig6(PaperContext ctx) {
        return varied(ctx, "fig6", true, "Fig. 6. Stop distance in a takeover");
    }

    private static Section varied(PaperContext ctx, String key, boolean takeover,
            String title) {
        List<Encounter> list = new ArrayList<>();
        for (Protocol p : PROTOCOLS) {
            for (double v2 : List.of(5.0, 10.0, 15.0)) {
                for (double v1 : speeds(ctx, 1, takeover ? v2 - 1 : 15)) {
                    list.add(new Encounter(p, v1, v2, takeover));
                }
            }
        }
        double[] d = fly(ctx, list);
        Csv csv = new Csv("protocol,uav1_speed_ms,uav2_speed_ms,stop_distance_m");
        SvgPlot.Builder plot = SvgPlot.builder(title).xAxis("Speed of UAV 1", "m/s")
                .yAxis("Stop distance UAV-UAV", "m").yFromZero();
        for (Protocol p : PROTOCOLS) {
            for (double v2 : List.of(5.0, 10.0, 15.0)) {
                List<PlotPoint> pts = new ArrayList<>();
                for (int k = 0; k < list.size(); k++) {
                    Encounter e = list.get(k);
                    if (e.protocol() == p && e.v2() == v2) {
                        csv.row(p.label(), e.v1(), e.v2(), d[k]);
                        pts.add(new PlotPoint(e.v1(), d[k]));
                    }
                }
                plot.series(p.label() + ": UAV 2 at " + (int) v2 + " m/s", p == Protocol.MBCAP_E
                        ? SeriesStyle.LINE_AND_MARKERS : SeriesStyle.DASHED_LINE, pts);
            }
        }
        double maxI = 0;
        double maxE = 0;
        for (int k = 0; k < list.size(); k++) {
            if (Double.isFinite(d[k])) {
                if (list.get(k).protocol() == Protocol.MBCAP_I) {
                    maxI = Math.max(maxI, d[k]);
                } else {
                    maxE = Math.max(maxE, d[k]);
                }
            }
        }
        String claim = takeover ? "stop_distance_mbcap_i_max_takeover_m"
                : "stop_distance_mbcap_i_max_face_to_face_m";
        List<String> checks = List.of(closer(list, d) + " of " + list.size() / 2 + " speed "
                + "pairs where MBCAP-e stops the UAVs closer than MBCAP-i (the paper: all)",
                "Largest MBCAP-i stop distance: " + Markdown.num(maxI, 0) + " m (the paper: up "
                        + "to " + ctx.reference().claim(claim).asInt() + " m); MBCAP-e: "
                        + Markdown.num(maxE, 0) + " m. Ours is larger for the reason given "
                        + "under Fig. 5a: a 25 s horizon at every speed.");
        Markdown md = new Markdown().figure(key + ".svg", title).bullets(checks);
        return new Section(key, title, md.toString(), Section.files(key + ".csv",
                csv.toString(), key + ".svg", plot.build().toSvg()));
    }

    private static List<Double> speeds(PaperContext ctx, double from, double to) {
        List<Double> out = new ArrayList<>();
        double step = ctx.quick() ? Math.max(2, (to - from) / 2) : 1;
        for (double v = from; v <= to + 1e-9; v += step) {
            out.add(v);
        }
        return out;
    }

    private static long closer(List<Encounter> list, double[] d) {
        long n = 0;
        for (int k = 0; k < list.size(); k++) {
            Encounter e = list.get(k);
            if (e.protocol() != Protocol.MBCAP_E) {
                continue;
            }
            for (int j = 0; j < list.size(); j++) {
                Encounter o = list.get(j);
                if (o.protocol() == Protocol.MBCAP_I && o.v1() == e.v1() && o.v2() == e.v2()
                        && d[k] < d[j]) {
                    n++;
                }
            }
        }
        return n;
    }

    /**
     * Returns the correlation of stop distance with speed for protocol {@code p}: detection
     * happens on one-second check cycles, so single points jitter by up to the closing speed
     * times a second; the trend is what the paper describes.
     */
    private static double trend(List<Encounter> list, double[] d, Protocol p) {
        List<double[]> xy = new ArrayList<>();
        for (int k = 0; k < list.size(); k++) {
            if (list.get(k).protocol() == p && Double.isFinite(d[k])) {
                xy.add(new double[] {list.get(k).v1(), d[k]});
            }
        }
        double mx = xy.stream().mapToDouble(a -> a[0]).average().orElse(0);
        double my = xy.stream().mapToDouble(a -> a[1]).average().orElse(0);
        double sxy = 0;
        double sxx = 0;
        double syy = 0;
        for (double[] a : xy) {
            sxy += (a[0] - mx) * (a[1] - my);
            sxx += (a[0] - mx) * (a[0] - mx);
            syy += (a[1] - my) * (a[1] - my);
        }
        return sxx == 0 || syy == 0 ? Double.NaN : sxy / Math.sqrt(sxx * syy);
    }

    /** Flies each encounter and returns the distance between the UAVs once both stopped. */
    private static double[] fly(PaperContext ctx, List<Encounter> list) {
        List<Scenario> scenarios = new ArrayList<>();
        for (Encounter e : list) {
            scenarios.add(scenario(e, ctx.seed()));
        }
        RunOptions tracks = new RunOptions(1, false, Optional.empty(), Optional.empty(),
                () -> false);
        List<Double> out = ctx.runs().map("stops", scenarios, tracks,
                EncounterFigures::stopDistance);
        return out.stream().mapToDouble(Double::doubleValue).toArray();
    }

    private static Scenario scenario(Encounter e, long seed) {
        UtmProjection proj = UtmProjection.forHome(PaperContext.origin());
        UtmPoint o = proj.toUtm(PaperContext.origin());
        double limit;
        List<UavSpec> uavs;
        if (e.takeover()) {
            double gap = 400;
            double catchUp = gap / (e.v2() - e.v1());
            double length = gap + e.v2() * (catchUp + 200);
            limit = catchUp + 120;
            uavs = List.of(new UavSpec(1, e.v1(), mission(proj, o, gap, gap + length), "inline",
                    0), new UavSpec(2, e.v2(), mission(proj, o, 0, length), "inline", 0));
        } else {
            double half = 1500;
            limit = 2 * half / (e.v1() + e.v2()) + 120;
            uavs = List.of(new UavSpec(1, e.v1(), mission(proj, o, -half, half), "inline", 0),
                    new UavSpec(2, e.v2(), mission(proj, o, half, -half), "inline", 0));
        }
        return PaperContext.ofUavs("stop-" + e.v1() + "-" + e.v2(), e.protocol(), seed, limit,
                uavs);
    }

    private static Mission mission(UtmProjection proj, UtmPoint o, double fromEast,
            double toEast) {
        GeoPoint a = proj.toGeo(new UtmPoint(o.x() + fromEast, o.y(), 0));
        GeoPoint b = proj.toGeo(new UtmPoint(o.x() + toEast, o.y(), 0));
        return new Mission(List.of(
                MissionItem.of(MissionCommand.TAKEOFF, MissionFrame.GLOBAL_RELATIVE_ALT,
                        new GeoPoint(a.latitudeDeg(), a.longitudeDeg(), ALTITUDE)),
                MissionItem.of(MissionCommand.WAYPOINT, MissionFrame.GLOBAL_RELATIVE_ALT,
                        new GeoPoint(b.latitudeDeg(), b.longitudeDeg(), ALTITUDE)),
                MissionItem.of(MissionCommand.LAND, MissionFrame.GLOBAL_RELATIVE_ALT,
                        new GeoPoint(0, 0, 0))));
    }

    /** The distance between the UAVs when the second of them entered Stand still, or NaN. */
    static double stopDistance(SimulationResult r) {
        double t = 0;
        for (SimUav u : r.uavs()) {
            double stopped = Double.NaN;
            for (StateSpan s : u.states()) {
                if (s.state() == ProtocolState.STAND_STILL) {
                    stopped = s.from();
                    break;
                }
            }
            if (Double.isNaN(stopped)) {
                return Double.NaN;
            }
            t = Math.max(t, stopped);
        }
        UtmPoint a = at(r.uavs().get(0).track(), t);
        UtmPoint b = at(r.uavs().get(1).track(), t);
        return a.distance2d(b);
    }

    /** Returns the position recorded at time {@code t}, interpolated between samples. */
    private static UtmPoint at(List<TrackPoint> track, double t) {
        for (int i = 1; i < track.size(); i++) {
            TrackPoint p = track.get(i);
            if (p.t() >= t) {
                TrackPoint q = track.get(i - 1);
                double f = p.t() == q.t() ? 0 : (t - q.t()) / (p.t() - q.t());
                return q.position().interpolate(p.position(), Math.max(0, Math.min(1, f)));
            }
        }
        return track.get(track.size() - 1).position();
    }
}
