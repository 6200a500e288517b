package org.mbcap.sim.paper;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.run.RunOptions;
import org.mbcap.sim.run.SimulationResult;
import org.mbcap.sim.scenario.Protocol;
import org.mbcap.sim.scenario.Scenario;

/**
 * Tables 1 and 2 of the paper: the flight time overhead of each UAV in the two-UAV scenarios
 * of §5.2 (and in wind), with MBCAP-i and MBCAP-e against the same flight without protocol;
 * each experiment repeated, the worst result kept (as the paper does).
 */
final class OverheadTables {

    /** One scenario of a table. */
    private record Case(int scenario, String file, String wind) {
    }

    private static final List<Case> TABLE1 = List.of(new Case(1, "s1-perpendicular", ""),
            new Case(2, "s2-takeover", ""), new Case(3, "s3-face-to-face", ""),
            new Case(4, "s4-angled", ""), new Case(5, "s5-angled-opposite", ""),
            new Case(6, "s6-crop-field", ""));

    private static final List<Case> TABLE2 = List.of(
            new Case(1, "s1-crosswind-headwind", "crosswind/headwind"),
            new Case(1, "s1-crosswind-tailwind", "crosswind/tailwind"),
            new Case(2, "s2-headwind-headwind", "headwind/headwind"),
            new Case(2, "s2-tailwind-tailwind", "tailwind/tailwind"));

    private static final List<Protocol> PROTOCOLS = List.of(Protocol.MBCAP_I, Protocol.MBCAP_E);

    /** What one run gave; then the worst of the repetitions of one case and protocol. */
    record Outcome(double[] flightTime, long collisions, int deadlockFailures,
            boolean finished) {
    }

    /** The runs of a table, with the case and protocol of each. */
    private record Plan(List<PaperRun<Outcome>> runs, List<Case> caseOf,
            List<Protocol> protocolOf) {
    }

    private OverheadTables() {
    }

    /** Returns the runs of Table 1. */
    static List<PaperRun<Outcome>> table1Runs(PaperContext ctx) {
        return plan(ctx, TABLE1).runs();
    }

    /** Returns the runs of Table 2. */
    static List<PaperRun<Outcome>> table2Runs(PaperContext ctx) {
        return plan(ctx, TABLE2).runs();
    }

    /** Reproduces Table 1. */
    static Section table1(PaperContext ctx) {
        Map<Case, Map<Protocol, Outcome>> results = worst(ctx, TABLE1);
        Csv csv = new Csv("scenario,uav,protocol,on_s,off_s,delta_s");
        List<List<String>> rows = new ArrayList<>();
        List<Double> ratios = new ArrayList<>();
        int lowerUav1 = 0;
        int lowerUav2 = 0;
        long collisions = 0;
        for (Case c : TABLE1) {
            Outcome off = results.get(c).get(Protocol.NONE);
            for (int uav = 1; uav <= 2; uav++) {
                double[] deltas = new double[2];
                for (int k = 0; k < 2; k++) {
                    Protocol p = PROTOCOLS.get(k);
                    Outcome on = results.get(c).get(p);
                    collisions += on.collisions();
                    double delta = on.flightTime()[uav - 1] - off.flightTime()[uav - 1];
                    deltas[k] = delta;
                    csv.row(c.scenario(), uav, p.label(), on.flightTime()[uav - 1],
                            off.flightTime()[uav - 1], delta);
                    double[] paper = ctx.reference().table1(c.scenario(), uav, p.label());
                    rows.add(List.of(Integer.toString(c.scenario()), Integer.toString(uav),
                            p.label(), Markdown.minSec(on.flightTime()[uav - 1]) + " / "
                                    + Markdown.minSec(paper[0]),
                            Markdown.minSec(off.flightTime()[uav - 1]) + " / "
                                    + Markdown.minSec(paper[1]),
                            Markdown.num(delta, 0) + " / " + Markdown.num(paper[2], 0),
                            Verdicts.overhead(delta, paper[2], uav, on)));
                    if (!failed(on) && paper[2] > 0 && !Double.isNaN(paper[2])) {
                        ratios.add(delta / paper[2]);
                    }
                }
                if (deltas[1] < deltas[0]) {
                    if (uav == 1) {
                        lowerUav1++;
                    } else {
                        lowerUav2++;
                    }
                }
            }
        }
        Markdown md = new Markdown();
        md.paragraph("Flight time with the protocol (on), without it (off) and the overhead "
                + "(Δ = on − off) per UAV; UAV 2 has priority. Each cell: ours / paper's. "
                + ctx.reps() + " repetition(s) with different seeds, the worst kept.");
        md.table(List.of("scenario", "UAV", "protocol", "on", "off", "Δ (s)", "verdict"), rows);
        long close = rows.stream().filter(r -> r.get(6).startsWith("close")).count();
        md.bullets(List.of(
                "Collisions (soft or hard, without landing UAVs: the paper's way) in all "
                        + "runs with a protocol: " + collisions + " (the paper: none)",
                close + " of " + rows.size() + " overheads within ±50 % of the paper's",
                "MBCAP-e's overhead lower than MBCAP-i's: UAV 1 in " + lowerUav1 + " of "
                        + TABLE1.size() + " scenarios, UAV 2 in " + lowerUav2 + " of "
                        + TABLE1.size() + " (the paper: all)",
                Verdicts.overheadNote(ratios, PaperContext.PROFILE.name(),
                        PaperContext.PROFILE.defaults().wpAccel())));
        return new Section("table1", "Table 1. Flight time overhead", md.toString(),
                Section.files("table1.csv", csv.toString()));
    }

    /** Reproduces Table 2. */
    static Section table2(PaperContext ctx) {
        Map<Case, Map<Protocol, Outcome>> results = worst(ctx, TABLE2);
        Csv csv = new Csv("scenario,wind,uav,protocol,on_s,off_s,delta_s");
        List<List<String>> rows = new ArrayList<>();
        long collisions = 0;
        JsonNode paperRows = ctx.reference().rows("table2_wind");
        int row = 0;
        for (Case c : TABLE2) {
            Outcome off = results.get(c).get(Protocol.NONE);
            for (int uav = 1; uav <= 2; uav++) {
                JsonNode paper = paperRows.get(row++);
                for (Protocol p : PROTOCOLS) {
                    Outcome on = results.get(c).get(p);
                    collisions += on.collisions();
                    double delta = on.flightTime()[uav - 1] - off.flightTime()[uav - 1];
                    csv.row(c.scenario(), c.wind(), uav, p.label(), on.flightTime()[uav - 1],
                            off.flightTime()[uav - 1], delta);
                    boolean e = p == Protocol.MBCAP_E;
                    double paperOn = e ? PaperReference.seconds(paper.get(5)) : Double.NaN;
                    double paperOff = e ? PaperReference.seconds(paper.get(6)) : Double.NaN;
                    double paperDelta = PaperReference.seconds(paper.get(e ? 7 : 4));
                    rows.add(List.of(Integer.toString(c.scenario()), c.wind(),
                            Integer.toString(uav), p.label(), Markdown.minSec(
                                    on.flightTime()[uav - 1]) + " / "
                                    + Markdown.minSec(paperOn), Markdown.minSec(
                                    off.flightTime()[uav - 1]) + " / "
                                    + Markdown.minSec(paperOff), Markdown.num(delta, 0)
                                    + " / " + Markdown.num(paperDelta, 0),
                            Verdicts.overhead(delta, paperDelta, uav, on)));
                }
            }
        }
        Markdown md = new Markdown();
        md.paragraph("Scenarios 1 and 2 in a constant 20 m/s wind (winds named UAV 1 / UAV 2). "
                + "Each cell: ours / paper's (the paper gives only Δ for MBCAP-i).");
        md.table(List.of("scenario", "wind", "UAV", "protocol", "on", "off", "Δ (s)",
                "verdict"), rows);
        md.bullets(List.of("Collisions (without landing UAVs: the paper's way) in all runs "
                + "with a protocol: " + collisions + " (the paper: none)", windNote(ctx)));
        return new Section("table2", "Table 2. Flight time overhead in wind", md.toString(),
                Section.files("table2.csv", csv.toString()));
    }

    /** The wind note of Table 2, from the scenario it flew and the profile that flew it. */
    private static String windNote(PaperContext ctx) {
        Scenario s = ctx.scenario(TABLE2.get(0).file());
        double angle = s.copterParams().getOrDefault("ANGLE_MAX",
                100 * s.vehicle().defaults().angleMaxDeg()) / 100;
        return Verdicts.windNote(s.vehicle().name(), s.vehicle().maxAirSpeed(angle), angle,
                s.wind().speed());
    }

    /** Lists every case with each protocol and without, every repetition. */
    private static Plan plan(PaperContext ctx, List<Case> cases) {
        List<PaperRun<Outcome>> runs = new ArrayList<>();
        List<Case> caseOf = new ArrayList<>();
        List<Protocol> protocolOf = new ArrayList<>();
        RunOptions lean = new RunOptions(0, false, Optional.empty(), Optional.empty(),
                () -> false);
        for (Case c : cases) {
            Scenario base = ctx.scenario(c.file());
            for (Protocol p : List.of(Protocol.NONE, Protocol.MBCAP_I, Protocol.MBCAP_E)) {
                for (long seed : ctx.seeds()) {
                    runs.add(PaperRun.of("overhead." + c.file() + "." + p.label() + ".seed"
                            + seed, base.withProtocol(p).withSeed(seed), lean, Outcome.class,
                            OverheadTables::outcome));
                    caseOf.add(c);
                    protocolOf.add(p);
                }
            }
        }
        return new Plan(runs, caseOf, protocolOf);
    }

    private static Outcome outcome(SimulationResult r) {
        double[] t = new double[2];
        boolean finished = true;
        for (int i = 0; i < 2; i++) {
            SimUav u = r.uavs().get(i);
            finished &= !Double.isNaN(u.finishedAt());
            t[i] = u.finishedAt() - u.takeoffAt();
        }
        long failures = r.uavs().stream().filter(SimUav::emergencyLanded).count();
        return new Outcome(t, r.collisions().stream()
                .filter(e -> !e.involvesLanding()).count(), (int) failures, finished);
    }

    /** Returns the worst of the repetitions of every case and protocol, from the results. */
    private static Map<Case, Map<Protocol, Outcome>> worst(PaperContext ctx, List<Case> cases) {
        Plan plan = plan(ctx, cases);
        List<Outcome> outcomes = ctx.results(plan.runs());
        Map<Case, Map<Protocol, Outcome>> worst = new LinkedHashMap<>();
        for (int k = 0; k < outcomes.size(); k++) {
            worst.computeIfAbsent(plan.caseOf().get(k), x -> new LinkedHashMap<>())
                    .merge(plan.protocolOf().get(k), outcomes.get(k), OverheadTables::worse);
        }
        return worst;
    }

    private static Outcome worse(Outcome a, Outcome b) {
        double[] t = {Math.max(a.flightTime()[0], b.flightTime()[0]),
            Math.max(a.flightTime()[1], b.flightTime()[1])};
        return new Outcome(t, a.collisions() + b.collisions(), a.deadlockFailures()
                + b.deadlockFailures(), a.finished() && b.finished());
    }

    /** Tells whether {@code o} ended in an emergency landing or did not finish. */
    static boolean failed(Object o) {
        Outcome out = (Outcome) o;
        return out.deadlockFailures() > 0 || !out.finished();
    }
}
