package org.mbcap.sim.paper;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import org.mbcap.log.AtomicFiles;
import org.mbcap.sim.export.PlotPoint;
import org.mbcap.sim.export.SeriesStyle;
import org.mbcap.sim.export.SvgPlot;
import org.mbcap.sim.scenario.Protocol;
import org.mbcap.sim.study.StudyReport;

/**
 * Writes the safety study's outputs from its runs' results: {@code safety.md} (a table a part
 * and protocol, the cause table, the targets of issue 20 item 5 for MBCAP-e+), {@code
 * safety.csv}, {@code safety-causes.csv} and {@code safety.svg}. The same results give the
 * same bytes.
 */
final class SafetyReport {

    /** MBCAP-e+'s overhead per risk in the 100-UAV fleets may be this much above MBCAP-e's. */
    static final double OVERHEAD_MARGIN = 0.20;

    /** A paper scenario is "worse" with a mean overhead this much above MBCAP-e's... */
    static final double SCENARIO_MARGIN = 0.10;
    /** ... and at least this many seconds above it [s]. */
    static final double SCENARIO_SLACK = 1.0;

    /** One part flown with one protocol, summed over its runs. */
    record Row(String part, String protocol, int runs, long uavs, long hard,
            long hardWithoutLanding, long soft, long softWithoutLanding, long failures,
            long emergency, long risks, long unfinished, double overheadPerRisk,
            double meanOverhead, double minSeparation, Map<String, Long> causes) {
    }

    private SafetyReport() {
    }

    static StudyReport write(SafetyStudy study, List<SafetyStudy.Result> results, Path out)
            throws IOException {
        Files.createDirectories(out);
        Map<String, SafetyStudy.Result> reference = new HashMap<>();
        for (SafetyStudy.Result r : results) {
            if (r.protocol().equals(Protocol.NONE.label())) {
                reference.put(r.part() + "/" + r.caseId(), r);
            }
        }
        List<Row> rows = new ArrayList<>();
        for (String part : SafetyStudy.PARTS) {
            for (Protocol p : SafetyStudy.PROTOCOLS) {
                List<SafetyStudy.Result> of = results.stream().filter(r -> r.part().equals(part)
                        && r.protocol().equals(p.label())).toList();
                if (!of.isEmpty()) {
                    rows.add(row(part, p, of, reference));
                }
            }
        }
        List<String> targets = new ArrayList<>();
        boolean holds = targets(rows, results, reference, targets);

        Csv csv = new Csv("part,protocol,runs,uavs,hard_all,hard_without_landing,soft_all,"
                + "soft_without_landing,deadlock_failures,emergency_landings,risks,unfinished,"
                + "overhead_per_risk_s,mean_overhead_s,min_separation_m");
        for (Row r : rows) {
            csv.row(r.part(), r.protocol(), r.runs(), r.uavs(), r.hard(), r.hardWithoutLanding(),
                    r.soft(), r.softWithoutLanding(), r.failures(), r.emergency(), r.risks(),
                    r.unfinished(), r.overheadPerRisk(), r.meanOverhead(), r.minSeparation());
        }
        AtomicFiles.writeString(out.resolve("safety.csv"), csv.toString(), false);

        Csv causes = new Csv("part,protocol,cause,hard_collisions");
        for (Row r : rows) {
            for (SafetyCauses.Cause c : SafetyCauses.Cause.values()) {
                long n = r.causes().getOrDefault(c.key(), 0L);
                if (n > 0) {
                    causes.row(r.part(), r.protocol(), c.key(), n);
                }
            }
        }
        AtomicFiles.writeString(out.resolve("safety-causes.csv"), causes.toString(), false);
        AtomicFiles.writeString(out.resolve("safety.svg"), plot(rows), false);
        AtomicFiles.writeString(out.resolve("safety.md"), markdown(study, rows, targets, holds),
                false);
        return new StudyReport(out.resolve("safety.md"), holds, Optional.of(holds
                ? "MBCAP-e+ meets every target of issue 20" : "MBCAP-e+ MISSES A TARGET (see "
                        + "safety.md)"));
    }

    private static Row row(String part, Protocol p, List<SafetyStudy.Result> of,
            Map<String, SafetyStudy.Result> reference) {
        long uavs = 0;
        long hard = 0;
        long hardWl = 0;
        long soft = 0;
        long softWl = 0;
        long failures = 0;
        long emergency = 0;
        long risks = 0;
        long unfinished = 0;
        double overhead = 0;
        long compared = 0;
        double min = Double.POSITIVE_INFINITY;
        Map<String, Long> causes = new LinkedHashMap<>();
        for (SafetyStudy.Result r : of) {
            uavs += r.uavs();
            hard += r.hard();
            hardWl += r.hardWithoutLanding();
            soft += r.soft();
            softWl += r.softWithoutLanding();
            failures += r.deadlockFailures();
            emergency += r.emergencyLandings();
            risks += r.risks();
            unfinished += r.unfinished();
            if (r.minSeparation() != null) {
                min = Math.min(min, r.minSeparation());
            }
            r.causes().forEach((k, v) -> causes.merge(k, (long) v, Long::sum));
            SafetyStudy.Result ref = reference.get(r.part() + "/" + r.caseId());
            if (ref != null && p != Protocol.NONE) {
                for (Map.Entry<Long, Double> e : r.flightTimes().entrySet()) {
                    Double t0 = ref.flightTimes().get(e.getKey());
                    if (t0 != null) {
                        overhead += e.getValue() - t0;
                        compared++;
                    }
                }
            }
        }
        boolean on = p != Protocol.NONE;
        return new Row(part, p.label(), of.size(), uavs, hard, hardWl, soft, softWl, failures,
                emergency, risks, unfinished, on && risks > 0 ? overhead / risks : Double.NaN,
                on && compared > 0 ? overhead / compared : Double.NaN,
                Double.isFinite(min) ? min : Double.NaN, causes);
    }

    /** Checks the targets of issue 20 item 5 for MBCAP-e+; says each in {@code out}. */
    private static boolean targets(List<Row> rows, List<SafetyStudy.Result> results,
            Map<String, SafetyStudy.Result> reference, List<String> out) {
        String plus = Protocol.MBCAP_E_PLUS.label();
        String e = Protocol.MBCAP_E.label();
        boolean all = true;
        List<String> hardParts = new ArrayList<>();
        List<String> failParts = new ArrayList<>();
        long hard = 0;
        long failures = 0;
        for (Row r : rows) {
            if (!r.protocol().equals(plus)) {
                continue;
            }
            if (r.hard() > 0) {
                hardParts.add(r.part() + " " + r.hard());
                hard += r.hard();
            }
            if (r.failures() > 0) {
                failParts.add(r.part() + " " + r.failures());
                failures += r.failures();
            }
        }
        out.add(hardParts.isEmpty() ? "**met**: zero hard collisions (every one counted, "
                + "landing UAVs included) in every part"
                : "**not met**: zero hard collisions in every part; MBCAP-e+ has " + hard
                        + " (" + String.join(", ", hardParts) + "); the cause table says why");
        out.add(failParts.isEmpty() ? "**met**: zero deadlock failures in every part"
                : "**not met**: zero deadlock failures; MBCAP-e+ has " + failures + " ("
                        + String.join(", ", failParts) + ")");
        all &= hardParts.isEmpty() && failParts.isEmpty();
        Optional<Row> fe = find(rows, "fleet100", e);
        Optional<Row> fp = find(rows, "fleet100", plus);
        if (fe.isPresent() && fp.isPresent() && Double.isFinite(fe.get().overheadPerRisk())
                && Double.isFinite(fp.get().overheadPerRisk())) {
            double limit = fe.get().overheadPerRisk() * (1 + OVERHEAD_MARGIN);
            double ratio = fp.get().overheadPerRisk() / fe.get().overheadPerRisk();
            boolean ok = fp.get().overheadPerRisk() <= limit;
            all &= ok;
            out.add(String.format(Locale.ROOT, "**%s**: mean overhead per risk in the 100-UAV "
                    + "fleets at most %.0f %% above MBCAP-e's: %.1f s against %.1f s (%+.0f %%"
                    + "%s)", ok ? "met" : "not met", OVERHEAD_MARGIN * 100,
                    fp.get().overheadPerRisk(), fe.get().overheadPerRisk(), (ratio - 1) * 100,
                    ok ? "" : String.format(Locale.ROOT, ", %.1f s over the limit",
                            fp.get().overheadPerRisk() - limit)));
        } else {
            all = false;
            out.add("**not shown**: the overhead per risk of the 100-UAV fleets needs risks "
                    + "under both MBCAP-e and MBCAP-e+");
        }
        List<String> worse = new ArrayList<>();
        int scenarios = 0;
        for (String name : new String[] {"s1-perpendicular", "s2-takeover", "s3-face-to-face",
            "s4-angled", "s5-angled-opposite"}) {
            Map<String, double[]> by = new HashMap<>();
            for (SafetyStudy.Result r : results) {
                if (!r.part().equals("gps") || !r.caseId().startsWith(name + ".bias0.")) {
                    continue;
                }
                SafetyStudy.Result ref = reference.get(r.part() + "/" + r.caseId());
                double[] acc = by.computeIfAbsent(r.protocol(), k -> new double[4]);
                acc[0] += r.soft() + r.hard();
                acc[1] += r.deadlockFailures();
                for (Map.Entry<Long, Double> t : r.flightTimes().entrySet()) {
                    Double t0 = ref == null ? null : ref.flightTimes().get(t.getKey());
                    if (t0 != null) {
                        acc[2] += t.getValue() - t0;
                        acc[3]++;
                    }
                }
            }
            double[] pe = by.get(e);
            double[] pp = by.get(plus);
            if (pe == null || pp == null) {
                continue;
            }
            scenarios++;
            double oe = pe[3] > 0 ? pe[2] / pe[3] : 0;
            double op = pp[3] > 0 ? pp[2] / pp[3] : 0;
            List<String> why = new ArrayList<>();
            if (pp[0] > pe[0]) {
                why.add(String.format(Locale.ROOT, "%.0f collisions against %.0f", pp[0],
                        pe[0]));
            }
            if (pp[1] > pe[1]) {
                why.add(String.format(Locale.ROOT, "%.0f deadlock failures against %.0f", pp[1],
                        pe[1]));
            }
            if (op > oe * (1 + SCENARIO_MARGIN) && op > oe + SCENARIO_SLACK) {
                why.add(String.format(Locale.ROOT, "mean overhead %.1f s against %.1f s", op,
                        oe));
            }
            if (!why.isEmpty()) {
                worse.add(name + ": " + String.join(", ", why));
            }
        }
        if (scenarios == 0) {
            out.add("**not shown**: the paper's two-UAV scenarios without GPS bias are not in "
                    + "this study (--quick)");
            all = false;
        } else {
            all &= worse.isEmpty();
            out.add(worse.isEmpty() ? String.format(Locale.ROOT, "**met**: no two-UAV "
                    + "scenario of the paper (%d flown without GPS bias) worse than MBCAP-e "
                    + "(more collisions or deadlock failures, or a mean overhead more than %.0f "
                    + "%% and %.0f s above)", scenarios, SCENARIO_MARGIN * 100, SCENARIO_SLACK)
                    : "**not met**: a two-UAV scenario of the paper worse than MBCAP-e: "
                            + String.join("; ", worse));
        }
        return all;
    }

    private static Optional<Row> find(List<Row> rows, String part, String protocol) {
        return rows.stream().filter(r -> r.part().equals(part) && r.protocol().equals(protocol))
                .findFirst();
    }

    private static String markdown(SafetyStudy study, List<Row> rows, List<String> targets,
            boolean holds) {
        Markdown md = new Markdown();
        StringBuilder head = new StringBuilder("# Safety study (issue 20)\n\n");
        md.paragraph("`mbcap-sim " + study.title() + "`. Every case flies under none, "
                + "MBCAP-e, MBCAP-i and MBCAP-e+; the case without protocol is the reference of "
                + "the overheads. Cases a part: " + study.sizes() + (study.quick()
                        ? ". **Quick variant**: small fleets and one case a part, for tests; "
                        + "not the study's figures." : "."));
        md.paragraph("Collisions are events below 5 m (soft) and 4 m (hard) horizontally, "
                + "within 20 m vertically. **all** counts every event; **w/o landing** leaves "
                + "out those with a landing UAV, the paper's way (Table 4). A UAV holding at "
                + "its mission end is not landing. Overhead per risk: the flight time the "
                + "protocol added, summed over the UAVs that finished with and without it, "
                + "divided by the risks detected; mean overhead: the same sum per UAV.");
        List<List<String>> table = new ArrayList<>();
        for (Row r : rows) {
            table.add(List.of(r.part(), r.protocol(), Integer.toString(r.runs()),
                    Long.toString(r.hard()), Long.toString(r.hardWithoutLanding()),
                    Long.toString(r.soft()), Long.toString(r.softWithoutLanding()),
                    Long.toString(r.failures()), Long.toString(r.emergency()),
                    Long.toString(r.risks()), Markdown.num(r.overheadPerRisk(), 1),
                    Markdown.num(r.meanOverhead(), 1), Long.toString(r.unfinished()),
                    Markdown.num(r.minSeparation(), 2)));
        }
        md.table(List.of("part", "protocol", "runs", "hard (all)", "hard (w/o landing)",
                "soft (all)", "soft (w/o landing)", "deadlock failures", "emergency landings",
                "risks", "overhead per risk (s)", "mean overhead (s)", "unfinished UAVs",
                "min separation (m)"), table);
        md.figure("safety.svg", "Hard collisions per run (every one counted), by part, under "
                + "MBCAP-e, MBCAP-i and MBCAP-e+ (without protocol: the table).");
        Markdown causes = new Markdown();
        causes.paragraph("Hard collisions by cause, over every part, classified from each "
                + "run's own event log (events.jsonl: protocol states, risks and collisions; "
                + "SafetyCauses says the rules, first match wins).");
        List<List<String>> ct = new ArrayList<>();
        for (SafetyCauses.Cause c : SafetyCauses.Cause.values()) {
            List<String> line = new ArrayList<>(List.of(c.label()));
            long sum = 0;
            for (Protocol p : SafetyStudy.PROTOCOLS) {
                long n = 0;
                for (Row r : rows) {
                    if (r.protocol().equals(p.label())) {
                        n += r.causes().getOrDefault(c.key(), 0L);
                    }
                }
                sum += n;
                line.add(Long.toString(n));
            }
            if (sum > 0) {
                ct.add(line);
            }
        }
        List<String> header = new ArrayList<>(List.of("cause"));
        SafetyStudy.PROTOCOLS.forEach(p -> header.add(p.label()));
        if (ct.isEmpty()) {
            causes.paragraph("No hard collision in any run.");
        } else {
            causes.table(header, ct);
        }
        Markdown t = new Markdown();
        t.paragraph("Issue 20 item 5, for MBCAP-e+: " + (holds ? "every target met."
                : "**not every target met**; the distances are below."));
        t.bullets(targets);
        return head + md.toString() + "\n## Causes of the hard collisions\n\n" + causes
                + "\n## Targets for MBCAP-e+\n\n" + t;
    }

    private static String plot(List<Row> rows) {
        // Without protocol the fleets collide tens of times a run: that would flatten the
        // protocols' lines to the axis, so it stays in the table and safety.csv.
        SvgPlot.Builder plot = SvgPlot.builder("Safety: hard collisions per run (all) by part")
                .xAxis("part (" + partLegend() + ")", "").yAxis("hard collisions per run", "")
                .yFromZero();
        for (Protocol p : SafetyStudy.PROTOCOLS) {
            if (p == Protocol.NONE) {
                continue;
            }
            List<PlotPoint> pts = new ArrayList<>();
            for (Row r : rows) {
                if (r.protocol().equals(p.label())) {
                    pts.add(new PlotPoint(SafetyStudy.PARTS.indexOf(r.part()) + 1,
                            (double) r.hard() / r.runs()));
                }
            }
            plot.series(p.label(), p == Protocol.MBCAP_E_PLUS ? SeriesStyle.LINE_AND_MARKERS
                    : SeriesStyle.DASHED_LINE, pts);
        }
        return plot.build().toSvg();
    }

    private static String partLegend() {
        List<String> s = new ArrayList<>();
        for (int i = 0; i < SafetyStudy.PARTS.size(); i++) {
            s.add((i + 1) + " " + SafetyStudy.PARTS.get(i));
        }
        return String.join(", ", s);
    }
}
