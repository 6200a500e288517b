package org.mbcap.sim.paper;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.mbcap.sim.export.PlotPoint;
import org.mbcap.sim.export.SeriesStyle;
import org.mbcap.sim.export.SvgPlot;
import org.mbcap.sim.scenario.Protocol;

/**
 * Table 4, Table 5 and Figures 16-19 of the paper: what MBCAP does in random fleets of 25 to
 * 100 UAVs (§5.4), as means over the repetitions.
 */
final class FleetTables {

    private static final List<Protocol> PROTOCOLS = List.of(Protocol.MBCAP_I, Protocol.MBCAP_E);

    private FleetTables() {
    }

    /** Reproduces Table 4. */
    static Section table4(PaperContext ctx) {
        FleetStudy f = ctx.fleets();
        Csv csv = new Csv("protocol,uavs,collisions_expected,risks_detected,soft_collisions,"
                + "hard_collisions,deadlocks_avoided,deadlock_failures");
        List<List<String>> rows = new ArrayList<>();
        JsonNode paper = ctx.reference().rows("table4_scalability_means_per_experiment");
        int row = 0;
        List<String> checks = new ArrayList<>();
        for (Protocol p : PROTOCOLS) {
            for (int size : PaperContext.FLEET_SIZES) {
                double expected = mean(f.of(size, Protocol.NONE), r -> r.softCollisions());
                List<FleetStudy.Run> runs = f.of(size, p);
                double risks = mean(runs, r -> r.risks());
                double soft = mean(runs, r -> r.softCollisions());
                double hard = mean(runs, r -> r.hardCollisions());
                double avoided = mean(runs, r -> r.deadlocksSolved());
                double failures = mean(runs, r -> r.deadlocksFailed());
                csv.row(p.label(), size, expected, risks, soft, hard, avoided, failures);
                JsonNode pr = paper.get(row++);
                String verdict = Verdicts.row(List.of(
                        new Verdicts.Figure("expected", expected, pr.get(2).asDouble(), 1),
                        new Verdicts.Figure("risks/2", risks / 2, pr.get(3).asDouble(), 1),
                        new Verdicts.Figure("soft", soft, pr.get(4).asDouble(), 0.5),
                        new Verdicts.Figure("hard", hard, pr.get(5).asDouble(), 0.5),
                        new Verdicts.Figure("avoided", avoided, pr.get(6).asDouble(), 0.5),
                        new Verdicts.Figure("failures", failures, pr.get(7).asDouble(), 0.5)));
                rows.add(List.of(p.label(), Integer.toString(size), pair(expected, pr.get(2)),
                        pair(risks, pr.get(3)), pair(soft, pr.get(4)), pair(hard, pr.get(5)),
                        pair(avoided, pr.get(6)), pair(failures, pr.get(7)), verdict));
            }
        }
        for (int size : PaperContext.FLEET_SIZES) {
            double ri = mean(f.of(size, Protocol.MBCAP_I), r -> r.risks());
            double re = mean(f.of(size, Protocol.MBCAP_E), r -> r.risks());
            double ci = mean(f.of(size, Protocol.MBCAP_I), r -> r.softCollisions());
            double ce = mean(f.of(size, Protocol.MBCAP_E), r -> r.softCollisions());
            double di = mean(f.of(size, Protocol.MBCAP_I), r -> r.deadlocksFailed());
            double de = mean(f.of(size, Protocol.MBCAP_E), r -> r.deadlocksFailed());
            checks.add(String.format(java.util.Locale.ROOT, "%d UAVs: MBCAP-e detects %s risks "
                    + "than MBCAP-i (%.1f vs %.1f), has %s soft collisions (%.2f vs %.2f) and "
                    + "%s deadlock failures (%.2f vs %.2f)", size, re < ri ? "fewer" : "**not "
                    + "fewer**", re, ri, ce <= ci ? "no more" : "**more**", ce, ci,
                    de <= di ? "no more" : "**more**", de, di));
        }
        double eFailures = f.all(Protocol.MBCAP_E).stream().mapToInt(r -> r.deadlocksFailed())
                .sum();
        checks.add("MBCAP-e deadlock failures over all fleets: " + (long) eFailures
                + " (the paper: 0)");
        Markdown md = new Markdown();
        md.paragraph("Means per experiment over " + ctx.fleetReps() + " random fleet(s) per size "
                + "(Algorithms 1-2: 5 x 5 km, 100 m apart, Gauss-Markov missions"
                + (ctx.quick() ? " cut to 12 waypoints for the quick variant" : " of 100 "
                        + "waypoints") + "). Collisions are events below 5 m (soft) and 4 m "
                + "(hard), without the landing UAVs: the paper's way (`run` and metrics.json "
                + "count every collision, and give this figure apart); \"expected\" comes "
                + "from the same fleets "
                + "flown without protocol. Each cell: ours / paper's.");
        md.table(List.of("protocol", "UAVs", "collisions expected", "risks detected",
                "soft collisions", "hard collisions", "deadlocks avoided", "deadlock failures",
                "verdict"), rows);
        checks.add(Verdicts.RISKS_NOTE);
        checks.add(Verdicts.smallCountsNote(ctx.fleetReps()));
        checks.add(Verdicts.MBCAP_I_NOTE);
        md.bullets(checks);
        return new Section("table4", "Table 4. Collision avoidance in random fleets",
                md.toString(), Section.files("table4.csv", csv.toString()));
    }

    /** Reproduces Table 5. */
    static Section table5(PaperContext ctx) {
        FleetStudy f = ctx.fleets();
        Csv csv = new Csv("protocol,flight_time_min_s,flight_time_mean_s,flight_time_max_s,"
                + "flight_time_max_overhead_s,flight_length_min_m,flight_length_mean_m,"
                + "flight_length_max_m,flight_length_max_overhead_m,mean_speed_ms");
        JsonNode paper = ctx.reference().rows("table5_performance_means_per_experiment");
        double eTimeRatio = Double.NaN;
        double eLengthRatio = Double.NaN;
        List<List<String>> rows = new ArrayList<>();
        int row = 0;
        for (Protocol p : List.of(Protocol.NONE, Protocol.MBCAP_I, Protocol.MBCAP_E)) {
            double[] s = new double[9];
            List<FleetStudy.Run> runs = f.all(p);
            for (FleetStudy.Run run : runs) {
                FleetStudy.Run ref = f.reference(run);
                double tMin = Double.POSITIVE_INFINITY;
                double tMax = 0;
                double tSum = 0;
                double lMin = Double.POSITIVE_INFINITY;
                double lMax = 0;
                double lSum = 0;
                double oMax = 0;
                double loMax = 0;
                double speedSum = 0;
                int n = 0;
                for (FleetStudy.Uav u : run.uavs().values()) {
                    if (!u.finished()) {
                        continue;
                    }
                    FleetStudy.Uav r = ref.uavs().get(u.id());
                    tMin = Math.min(tMin, u.flightTime());
                    tMax = Math.max(tMax, u.flightTime());
                    tSum += u.flightTime();
                    lMin = Math.min(lMin, u.pathLength());
                    lMax = Math.max(lMax, u.pathLength());
                    lSum += u.pathLength();
                    oMax = Math.max(oMax, u.flightTime() - r.flightTime());
                    loMax = Math.max(loMax, u.pathLength() - r.pathLength());
                    speedSum += u.pathLength() / u.flightTime();
                    n++;
                }
                double[] v = {tMin, tSum / n, tMax, oMax, lMin, lSum / n, lMax, loMax,
                    speedSum / n};
                for (int k = 0; k < 9; k++) {
                    s[k] += v[k] / runs.size();
                }
            }
            boolean ref = p == Protocol.NONE;
            String label = ref ? "reference" : p.label();
            csv.row(label, s[0], s[1], s[2], ref ? Double.NaN : s[3], s[4], s[5], s[6],
                    ref ? Double.NaN : s[7], s[8]);
            JsonNode pr = paper.get(row++);
            String[] names = {"time min", "time mean", "time max", "time overhead",
                "length min", "length mean", "length max", "length overhead", "speed"};
            List<Verdicts.Figure> figures = new ArrayList<>();
            for (int k = 0; k < 9; k++) {
                boolean overhead = k == 3 || k == 7;
                if (!(ref && overhead)) {
                    figures.add(new Verdicts.Figure(names[k], s[k], pr.get(k + 1).asDouble(),
                            0));
                }
            }
            if (p == Protocol.MBCAP_E) {
                eTimeRatio = s[3] / pr.get(4).asDouble();
                eLengthRatio = s[7] / pr.get(8).asDouble();
            }
            rows.add(List.of(label, pair(s[0], pr.get(1)), pair(s[1], pr.get(2)),
                    pair(s[2], pr.get(3)), ref ? "-" : pair(s[3], pr.get(4)),
                    pair(s[4], pr.get(5)), pair(s[5], pr.get(6)), pair(s[6], pr.get(7)),
                    ref ? "-" : pair(s[7], pr.get(8)), pair(s[8], pr.get(9), 2),
                    Verdicts.row(figures)));
        }
        Markdown md = new Markdown();
        md.paragraph("Flight time (s) and length (m) per UAV: minimum, mean and maximum within "
                + "an experiment, and the largest overhead of one UAV against the same fleet "
                + "without protocol, as means over every fleet of Table 4. Each cell: ours / "
                + "paper's.");
        md.table(List.of("protocol", "time min", "time mean", "time max", "max time overhead",
                "length min", "length mean", "length max", "max length overhead",
                "mean speed (m/s)", "verdict"), rows);
        md.bullets(List.of(Verdicts.maxOverheadNote(eTimeRatio, eLengthRatio)));
        return new Section("table5", "Table 5. Flight time and length in random fleets",
                md.toString(), Section.files("table5.csv", csv.toString()));
    }

    /** Reproduces Figures 16a and 16b: risks detected vs fleet size, total and per UAV. */
    static Section fig16(PaperContext ctx) {
        FleetStudy f = ctx.fleets();
        Csv csv = new Csv("protocol,uavs,risks_total,risks_per_uav");
        SvgPlot.Builder total = SvgPlot.builder("Fig. 16a. Risks detected per experiment")
                .xAxis("UAVs", "").yAxis("Risks detected", "").yFromZero();
        SvgPlot.Builder per = SvgPlot.builder("Fig. 16b. Risks detected per UAV")
                .xAxis("UAVs", "").yAxis("Risks detected per UAV", "").yFromZero();
        JsonNode paper = ctx.reference().rows("table4_scalability_means_per_experiment");
        for (Protocol p : PROTOCOLS) {
            List<PlotPoint> t = new ArrayList<>();
            List<PlotPoint> u = new ArrayList<>();
            List<PlotPoint> pt = new ArrayList<>();
            List<PlotPoint> pu = new ArrayList<>();
            for (int size : PaperContext.FLEET_SIZES) {
                double risks = mean(f.of(size, p), r -> r.risks());
                csv.row(p.label(), size, risks, risks / size);
                t.add(new PlotPoint(size, risks));
                u.add(new PlotPoint(size, risks / size));
                for (JsonNode r : paper) {
                    if (r.get(0).asText().equals(p.label()) && r.get(1).asInt() == size) {
                        pt.add(new PlotPoint(size, r.get(3).asDouble()));
                        pu.add(new PlotPoint(size, r.get(3).asDouble() / size));
                    }
                }
            }
            total.series(p.label() + " (ours)", SeriesStyle.LINE_AND_MARKERS, t);
            total.series(p.label() + " (paper)", SeriesStyle.DASHED_LINE, pt);
            per.series(p.label() + " (ours)", SeriesStyle.LINE_AND_MARKERS, u);
            per.series(p.label() + " (paper)", SeriesStyle.DASHED_LINE, pu);
        }
        Markdown md = new Markdown();
        md.figure("fig16a.svg", "Fig. 16a").figure("fig16b.svg", "Fig. 16b");
        md.paragraph("The paper finds total risks growing as O(n²) and risks per UAV as O(n), "
                + "and fewer with MBCAP-e (66.4 % of MBCAP-i's at 100 UAVs). Ours at 100 UAVs: "
                + Markdown.num(100 * mean(f.of(100, Protocol.MBCAP_E), r -> r.risks())
                        / mean(f.of(100, Protocol.MBCAP_I), r -> r.risks()), 1) + " %.");
        return new Section("fig16", "Figure 16. Risks detected", md.toString(), Section.files(
                "fig16.csv", csv.toString(), "fig16a.svg", total.build().toSvg(), "fig16b.svg",
                per.build().toSvg()));
    }

    /** Reproduces Figure 17: the share of UAVs by the number of risks they detected. */
    static Section fig17(PaperContext ctx) {
        FleetStudy f = ctx.fleets();
        Csv csv = new Csv("protocol,uavs,risks,share_of_uavs");
        SvgPlot.Builder plot = SvgPlot.builder("Fig. 17. UAVs by risks detected (100 UAVs)")
                .xAxis("Risks detected by a UAV", "").yAxis("Share of UAVs", "%").yFromZero();
        for (Protocol p : PROTOCOLS) {
            for (int size : PaperContext.FLEET_SIZES) {
                Map<Integer, Integer> histogram = new TreeMap<>();
                int n = 0;
                for (FleetStudy.Run run : f.of(size, p)) {
                    for (FleetStudy.Uav u : run.uavs().values()) {
                        histogram.merge(u.risks(), 1, Integer::sum);
                        n++;
                    }
                }
                List<PlotPoint> pts = new ArrayList<>();
                for (Map.Entry<Integer, Integer> e : histogram.entrySet()) {
                    double share = 100.0 * e.getValue() / n;
                    csv.row(p.label(), size, e.getKey(), share);
                    pts.add(new PlotPoint(e.getKey(), share));
                }
                if (size == 100) {
                    plot.series(p.label(), SeriesStyle.LINE_AND_MARKERS, pts);
                }
            }
        }
        Markdown md = new Markdown();
        md.figure("fig17.svg", "Fig. 17");
        md.paragraph("The paper: in general UAVs detect fewer risks with MBCAP-e, for any fleet "
                + "size. All sizes are in fig17.csv.");
        return new Section("fig17", "Figure 17. Distribution of UAVs by risks detected",
                md.toString(), Section.files("fig17.csv", csv.toString(), "fig17.svg",
                        plot.build().toSvg()));
    }

    /** Reproduces Figures 18 and 19: time overhead against risks. */
    static Section fig18and19(PaperContext ctx) {
        FleetStudy f = ctx.fleets();
        Csv c18 = new Csv("protocol,risks,mean_overhead_s,uavs");
        Csv c19 = new Csv("protocol,uavs,overhead_per_risk_s");
        SvgPlot.Builder p18 = SvgPlot.builder("Fig. 18. Time overhead vs risks per UAV")
                .xAxis("Risks detected by a UAV", "").yAxis("Time overhead", "s").yFromZero();
        SvgPlot.Builder p19 = SvgPlot.builder("Fig. 19. Time overhead per risk")
                .xAxis("UAVs", "").yAxis("Time overhead per risk", "s").yFromZero();
        List<String> notes = new ArrayList<>();
        for (Protocol p : PROTOCOLS) {
            Map<Integer, double[]> byRisks = new TreeMap<>();
            List<PlotPoint> perRisk = new ArrayList<>();
            for (int size : PaperContext.FLEET_SIZES) {
                double sum = 0;
                int n = 0;
                for (FleetStudy.Run run : f.of(size, p)) {
                    FleetStudy.Run ref = f.reference(run);
                    for (FleetStudy.Uav u : run.uavs().values()) {
                        FleetStudy.Uav r = ref.uavs().get(u.id());
                        if (!u.finished() || !r.finished()) {
                            continue;
                        }
                        double overhead = u.flightTime() - r.flightTime();
                        double[] acc = byRisks.computeIfAbsent(u.risks(), k -> new double[2]);
                        acc[0] += overhead;
                        acc[1]++;
                        if (u.risks() > 0) {
                            sum += overhead / u.risks();
                            n++;
                        }
                    }
                }
                double mean = n == 0 ? Double.NaN : sum / n;
                c19.row(p.label(), size, mean);
                perRisk.add(new PlotPoint(size, mean));
            }
            List<PlotPoint> pts = new ArrayList<>();
            for (Map.Entry<Integer, double[]> e : byRisks.entrySet()) {
                double mean = e.getValue()[0] / e.getValue()[1];
                c18.row(p.label(), e.getKey(), mean, (long) e.getValue()[1]);
                pts.add(new PlotPoint(e.getKey(), mean));
            }
            p18.series(p.label(), SeriesStyle.LINE_AND_MARKERS, pts);
            p19.series(p.label(), SeriesStyle.LINE_AND_MARKERS, perRisk);
            notes.add(p.label() + ": " + Markdown.num(perRisk.stream().mapToDouble(PlotPoint::y)
                    .filter(Double::isFinite).average().orElse(Double.NaN), 1)
                    + " s per risk on average (the paper: " + (p == Protocol.MBCAP_E
                            ? "below 25 s" : "above 30 s") + ")");
        }
        Markdown md = new Markdown();
        md.figure("fig18.svg", "Fig. 18").figure("fig19.svg", "Fig. 19");
        md.bullets(notes);
        return new Section("fig18", "Figures 18 and 19. Time overhead and risks",
                md.toString(), Section.files("fig18.csv", c18.toString(), "fig18.svg",
                        p18.build().toSvg(), "fig19.csv", c19.toString(), "fig19.svg",
                        p19.build().toSvg()));
    }

    private interface Metric {
        double of(FleetStudy.Run r);
    }

    private static double mean(List<FleetStudy.Run> runs, Metric m) {
        return runs.stream().mapToDouble(m::of).average().orElse(Double.NaN);
    }

    private static String pair(double ours, JsonNode paper) {
        return pair(ours, paper, ours >= 100 ? 0 : 2);
    }

    private static String pair(double ours, JsonNode paper, int decimals) {
        double p = paper == null || paper.isNull() ? Double.NaN : paper.asDouble();
        return Markdown.num(ours, decimals) + " / " + Markdown.num(p, decimals);
    }
}
