package org.mbcap.sim.paper;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.function.UnaryOperator;
import org.mbcap.log.AtomicFiles;
import org.mbcap.sim.copter.GpsErrorModel;
import org.mbcap.sim.export.PlotPoint;
import org.mbcap.sim.export.SeriesStyle;
import org.mbcap.sim.export.SvgPlot;
import org.mbcap.sim.faults.FaultInjector;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.run.RunOptions;
import org.mbcap.sim.run.Simulation;
import org.mbcap.sim.run.SimulationResult;
import org.mbcap.sim.scenario.FaultSpec;
import org.mbcap.sim.scenario.Protocol;
import org.mbcap.sim.scenario.Scenario;

/**
 * The robustness study of issue 7: the two-UAV scenarios 1-5 of paper §5.2 flown with MBCAP-e
 * under each injected fault at each level, every cell repeated with different seeds, against
 * the same flights without protocol and without faults. Writes {@code robustness.csv}, one SVG
 * a fault and {@code robustness.md} with what must hold and whether it does.
 */
public final class RobustnessMatrix {

    /** The CSV header, as issue 7 gives it. */
    static final String HEADER = "fault,level,scenario,reps,collisions_soft,collisions_hard,"
            + "min_separation_m,mean_overhead_s,deadlock_failures";

    private static final List<String> SCENARIOS = List.of("s1-perpendicular", "s2-takeover",
            "s3-face-to-face", "s4-angled", "s5-angled-opposite");
    private static final List<String> QUICK_SCENARIOS = List.of("s1-perpendicular",
            "s3-face-to-face");

    /** One fault at one level: its name, the level (in the fault's unit), how it is applied. */
    record Level(String fault, double level, UnaryOperator<Scenario> apply) {
    }

    /** What one run gave. */
    record Run(long soft, long hard, double minSeparation, double[] flightTime,
            boolean finished, int failures, FaultInjector.Report faults) {
    }

    /** One cell of the matrix: a fault level in one scenario, over the repetitions. */
    record Cell(Level level, int scenario, int reps, long soft, long hard, double minSeparation,
            double meanOverhead, int failures, int unfinished, long globalTimeouts,
            List<String> notes) {
    }

    private RobustnessMatrix() {
    }

    /** Units of each fault's level, for tables and axes. */
    private static final Map<String, String> UNITS = Map.of("loss", "share of frames lost",
            "burst", "mean share lost, bursts of 10 frames", "latency", "extra s (jitter ± half)",
            "gps", "GPS bias σ m", "radio-death", "UAV id (dies 2 s after the first risk)",
            "link-drop", "UAV id (10 s from the first risk)", "clock-jump",
            "jump s (UAV 1, 1 s after the first risk)", "non-cooperative",
            "UAV id flying without protocol");

    /** Returns the levels of every fault; {@code quick} keeps one or two of each. */
    static List<Level> levels(boolean quick) {
        List<Level> out = new ArrayList<>();
        for (double p : quick ? List.of(0.0, 0.3) : List.of(0.0, 0.1, 0.2, 0.3, 0.4, 0.5)) {
            out.add(new Level("loss", p, s -> s.withFaults(faults(p, Optional.empty(),
                    Optional.empty(), Optional.empty(), Optional.empty(), Optional.empty(),
                    Set.of()))));
        }
        for (double p : quick ? List.of(0.2) : List.of(0.1, 0.2, 0.3, 0.4)) {
            out.add(new Level("burst", p, s -> s.withFaults(faults(0, Optional.of(
                    new FaultSpec.BurstLoss(p, 10)), Optional.empty(), Optional.empty(),
                    Optional.empty(), Optional.empty(), Set.of()))));
        }
        for (double d : quick ? List.of(0.5) : List.of(0.1, 0.25, 0.5, 1.0)) {
            out.add(new Level("latency", d, s -> s.withFaults(faults(0, Optional.empty(),
                    Optional.of(new FaultSpec.Latency(d, d / 2)), Optional.empty(),
                    Optional.empty(), Optional.empty(), Set.of()))));
        }
        for (double m : quick ? List.of(5.0) : List.of(1.0, 2.0, 3.0, 5.0)) {
            out.add(new Level("gps", m, s -> s.withGpsError(GpsErrorModel.of(m, 0.5))));
        }
        FaultSpec.Trigger risk2 = new FaultSpec.Trigger(true, 2);
        FaultSpec.Trigger risk0 = new FaultSpec.Trigger(true, 0);
        FaultSpec.Trigger risk1 = new FaultSpec.Trigger(true, 1);
        for (long id : quick ? List.of(2L) : List.of(1L, 2L)) {
            out.add(new Level("radio-death", id, s -> s.withFaults(faults(0, Optional.empty(),
                    Optional.empty(), Optional.of(new FaultSpec.Outage(id, risk2,
                            Double.POSITIVE_INFINITY)), Optional.empty(), Optional.empty(),
                    Set.of()))));
        }
        for (long id : quick ? List.of(1L) : List.of(1L, 2L)) {
            out.add(new Level("link-drop", id, s -> s.withFaults(faults(0, Optional.empty(),
                    Optional.empty(), Optional.empty(), Optional.of(new FaultSpec.Outage(id,
                            risk0, 10)), Optional.empty(), Set.of()))));
        }
        for (double j : quick ? List.of(60.0) : List.of(-10.0, 10.0, 60.0)) {
            out.add(new Level("clock-jump", j, s -> s.withFaults(faults(0, Optional.empty(),
                    Optional.empty(), Optional.empty(), Optional.empty(), Optional.of(
                            new FaultSpec.ClockJump(1, risk1, j)), Set.of()))));
        }
        for (long id : quick ? List.of(2L) : List.of(1L, 2L)) {
            out.add(new Level("non-cooperative", id, s -> s.withFaults(faults(0,
                    Optional.empty(), Optional.empty(), Optional.empty(), Optional.empty(),
                    Optional.empty(), Set.of(id)))));
        }
        return out;
    }

    private static FaultSpec faults(double loss, Optional<FaultSpec.BurstLoss> burst,
            Optional<FaultSpec.Latency> latency, Optional<FaultSpec.Outage> death,
            Optional<FaultSpec.Outage> drop, Optional<FaultSpec.ClockJump> jump,
            Set<Long> nonCooperative) {
        return new FaultSpec(loss, burst, latency, death, drop, jump, nonCooperative);
    }

    /**
     * Returns the runs of the matrix: for each scenario, its flights without protocol and
     * without faults, then every level; each repeated with seeds {@code seed}, {@code seed +
     * 1}, ... The ids name scenario, level and seed, so the quick matrix's runs are the full
     * one's.
     */
    static List<PaperRun<Run>> runs(int reps, long seed, boolean quick) {
        List<Level> levels = levels(quick);
        PaperContext ctx = new PaperContext(reps, reps, seed, quick);
        RunOptions lean = new RunOptions(0, false, Optional.empty(), Optional.empty(),
                () -> false);
        List<PaperRun<Run>> runs = new ArrayList<>();
        for (String name : quick ? QUICK_SCENARIOS : SCENARIOS) {
            Scenario base = ctx.scenario(name).withProtocol(Protocol.MBCAP_E);
            for (long s : ctx.seeds()) {
                runs.add(PaperRun.withRun(name + ".off.seed" + s, name + " without protocol "
                        + "or faults, seed " + s, base.withProtocol(Protocol.NONE).withSeed(s),
                        lean, Run.class, RobustnessMatrix::run));
            }
            for (Level l : levels) {
                for (long s : ctx.seeds()) {
                    String level = l.fault() + "=" + levelText(l.level());
                    runs.add(PaperRun.withRun(name + "." + level + ".seed" + s, name + ", "
                            + "mbcap-e, " + l.fault() + " " + levelText(l.level()) + " ("
                            + UNITS.get(l.fault()) + "), seed " + s, l.apply().apply(
                                    base.withSeed(s)), lean, Run.class, RobustnessMatrix::run));
                }
            }
        }
        return runs;
    }

    /** Returns a level as ids show it: whole numbers without decimals. */
    private static String levelText(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e15 ? Long.toString((long) v)
                : Double.toString(v);
    }

    /**
     * Writes the files of the matrix from the result of every run of {@link #runs} (in that
     * order) into {@code out}, and tells whether what must hold holds.
     */
    static boolean write(List<Run> results, int reps, long seed, boolean quick, Path out)
            throws IOException {
        List<Level> levels = levels(quick);
        List<String> names = quick ? QUICK_SCENARIOS : SCENARIOS;
        List<Cell> cells = new ArrayList<>();
        int k = 0;
        for (int sc = 0; sc < names.size(); sc++) {
            List<Run> off = results.subList(k, k + reps);
            k += reps;
            for (Level l : levels) {
                cells.add(cell(l, scenarioNumber(names.get(sc)), off, results.subList(k,
                        k + reps)));
                k += reps;
            }
        }
        Files.createDirectories(out);
        Csv csv = new Csv(HEADER);
        for (Cell c : cells) {
            csv.row(c.level().fault(), c.level().level(), c.scenario(), c.reps(), c.soft(),
                    c.hard(), c.minSeparation(), c.meanOverhead(), c.failures());
        }
        write(out.resolve("robustness.csv"), csv.toString());
        Map<String, List<Cell>> byFault = new LinkedHashMap<>();
        cells.forEach(c -> byFault.computeIfAbsent(c.level().fault(), x -> new ArrayList<>())
                .add(c));
        for (Map.Entry<String, List<Cell>> e : byFault.entrySet()) {
            write(out.resolve("robustness-" + e.getKey() + ".svg"), plot(e.getKey(),
                    e.getValue()));
        }
        RobustnessReport report = new RobustnessReport(cells, byFault, UNITS);
        write(out.resolve("robustness.md"), report.markdown(reps, seed, quick));
        return report.holds();
    }

    private static int scenarioNumber(String name) {
        return name.charAt(1) - '0';
    }

    private static Run run(Simulation sim, SimulationResult r) {
        FaultInjector.Report faults = sim.faults().report();
        double[] t = new double[r.uavs().size()];
        boolean finished = true;
        for (int i = 0; i < t.length; i++) {
            SimUav u = r.uavs().get(i);
            // Ended: finished its mission, or on the ground disarmed (an emergency landing).
            finished &= !Double.isNaN(u.finishedAt())
                    || u.copter().landed() && !u.copter().armed();
            t[i] = u.finishedAt() - u.takeoffAt();
        }
        int failures = (int) r.uavs().stream().filter(SimUav::emergencyLanded).count();
        // The paper's way: without landing UAVs, as before issue 20.
        return new Run(r.collisionsWithoutLanding(
                        org.mbcap.sim.world.CollisionMonitor.Severity.SOFT),
                r.collisionsWithoutLanding(org.mbcap.sim.world.CollisionMonitor.Severity.HARD),
                r.minSeparation(), t, finished, failures, faults);
    }

    private static Cell cell(Level l, int scenario, List<Run> off, List<Run> on) {
        long soft = 0;
        long hard = 0;
        double min = Double.POSITIVE_INFINITY;
        double sum = 0;
        int n = 0;
        int failures = 0;
        int unfinished = 0;
        long timeouts = 0;
        List<String> notes = new ArrayList<>();
        for (int r = 0; r < on.size(); r++) {
            Run x = on.get(r);
            soft += x.soft();
            hard += x.hard();
            min = Math.min(min, x.minSeparation());
            failures += x.failures();
            timeouts += x.faults().globalTimeouts();
            if (!x.finished()) {
                unfinished++;
            }
            for (int u = 0; u < x.flightTime().length; u++) {
                double d = x.flightTime()[u] - off.get(r).flightTime()[u];
                if (Double.isFinite(d)) {
                    sum += d;
                    n++;
                }
            }
            if (r == 0) {
                notes.addAll(x.faults().notes());
            }
        }
        return new Cell(l, scenario, on.size(), soft, hard, min, n == 0 ? Double.NaN : sum / n,
                failures, unfinished, timeouts, notes);
    }

    private static String plot(String fault, List<Cell> cells) {
        SvgPlot.Builder plot = SvgPlot.builder("Robustness: " + fault + " — smallest separation "
                + "per scenario (MBCAP-e)").xAxis(UNITS.get(fault), "")
                .yAxis("Minimum separation", "m").yFromZero();
        Map<Integer, List<PlotPoint>> byScenario = new LinkedHashMap<>();
        for (Cell c : cells) {
            double y = Double.isFinite(c.minSeparation()) ? c.minSeparation() : 0;
            byScenario.computeIfAbsent(c.scenario(), x -> new ArrayList<>())
                    .add(new PlotPoint(c.level().level(), y));
        }
        byScenario.forEach((sc, pts) -> plot.series("scenario " + sc,
                SeriesStyle.LINE_AND_MARKERS, pts));
        double lo = cells.stream().mapToDouble(c -> c.level().level()).min().orElse(0);
        double hi = cells.stream().mapToDouble(c -> c.level().level()).max().orElse(1);
        if (hi == lo) {
            hi = lo + 1;
        }
        plot.series("hard collision (4 m)", SeriesStyle.DASHED_LINE, List.of(
                new PlotPoint(lo, 4), new PlotPoint(hi, 4)));
        return plot.build().toSvg();
    }

    private static void write(Path file, String text) throws IOException {
        AtomicFiles.writeString(file, text, false);
    }

    /** Formats {@code v} for the tables. */
    static String fmt(double v, int decimals) {
        return Double.isFinite(v) ? String.format(Locale.ROOT, "%." + decimals + "f", v) : "-";
    }
}
