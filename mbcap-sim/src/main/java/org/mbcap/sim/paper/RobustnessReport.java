package org.mbcap.sim.paper;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.function.Predicate;

/**
 * The Markdown of the robustness study: what must hold (issue 7) and whether it does, then a
 * table and a figure per fault.
 */
final class RobustnessReport {

    /** Independent loss up to this share must leave no hard collision (issue 7). */
    static final double LOSS_WITHOUT_HARD_COLLISIONS = 0.3;

    static final String GPS_NOTE = "GPS error: the protocol checks risk and plans the safe "
            + "spot from reported positions, with no margin for their error (as in the paper "
            + "and the reference); a relative bias of a few metres between two UAVs eats into "
            + "the moving-aside margin, so at 3-5 m the passing UAV can come within the "
            + "collision distances, and some encounters end in deadlock failures.";
    static final String CLOCK_NOTE = "Clock jump: here the protocol's own clock jumps, the "
            + "worst case; on a real node the protocol reads a monotonic clock "
            + "(System.nanoTime), which an NTP or manual wall-clock change does not move. A "
            + "forward jump of about the beacon expiry (10 s) makes every stored beacon expire "
            + "at once mid-encounter.";
    static final String LINK_NOTE = "Flight-controller link drop: while the link is down, "
            + "telemetry freezes and every command fails; the copter flies on in its mode.";

    private final List<RobustnessMatrix.Cell> cells;
    private final Map<String, List<RobustnessMatrix.Cell>> byFault;
    private final Map<String, String> units;

    RobustnessReport(List<RobustnessMatrix.Cell> cells,
            Map<String, List<RobustnessMatrix.Cell>> byFault, Map<String, String> units) {
        this.cells = cells;
        this.byFault = byFault;
        this.units = units;
    }

    private long sum(Predicate<RobustnessMatrix.Cell> which,
            java.util.function.ToLongFunction<RobustnessMatrix.Cell> what) {
        return cells.stream().filter(which).mapToLong(what).sum();
    }

    /** Hard collisions at independent loss up to 30 %. */
    long hardUpTo30() {
        return sum(c -> c.level().fault().equals("loss")
                && c.level().level() <= LOSS_WITHOUT_HARD_COLLISIONS + 1e-9,
                RobustnessMatrix.Cell::hard);
    }

    /** Runs in which some UAV neither landed nor finished. */
    long unfinished() {
        return sum(c -> true, RobustnessMatrix.Cell::unfinished);
    }

    /** Radio-death cells in which fewer global timeouts were taken than runs flown. */
    long silentPartnerMisses() {
        return cells.stream().filter(c -> c.level().fault().equals("radio-death")
                && (c.globalTimeouts() < c.reps() || c.hard() > 0 || c.unfinished() > 0))
                .count();
    }

    boolean holds() {
        return hardUpTo30() == 0 && unfinished() == 0 && silentPartnerMisses() == 0;
    }

    String markdown(int reps, long seed, boolean quick) {
        Markdown md = new Markdown();
        md.paragraph("# Robustness of MBCAP-e under injected faults");
        md.paragraph("Scenarios " + scenarios() + " of paper §5.2, MBCAP-e, " + reps
                + " repetition(s) a cell from seed " + seed + (quick ? " (quick variant: a "
                + "subset of levels and scenarios, not the full matrix)" : "") + ". Overhead: "
                + "flight time with the fault and the protocol minus the same flight (same "
                + "seed) without protocol and without faults, mean over UAVs and repetitions.");
        List<String> checks = new ArrayList<>();
        checks.add(verdict(hardUpTo30() == 0) + " Zero hard collisions (< 4 m) up to 30 % "
                + "independent beacon loss: " + hardUpTo30() + " found.");
        checks.add(verdict(unfinished() == 0) + " Every run ends with every UAV landed or "
                + "finished (none hovering forever): " + unfinished() + " run(s) did not.");
        checks.add(verdict(silentPartnerMisses() == 0) + " A silent partner (its radio dies 2 s "
                + "into the encounter) is handled by the global timeout of Fig. 2 (120 s): "
                + "every radio-death run took it, without collision, and ended; "
                + silentPartnerMisses() + " cell(s) did not.");
        md.bullets(checks);
        List<String> findings = new ArrayList<>();
        for (RobustnessMatrix.Cell c : cells) {
            String f = c.level().fault();
            if ((c.hard() > 0 || c.failures() > 0) && !f.equals("non-cooperative")) {
                findings.add(f + " at " + RobustnessMatrix.fmt(c.level().level(), 2)
                        + ", scenario " + c.scenario() + ": " + c.hard() + " hard collision(s), "
                        + c.failures() + " deadlock failure(s) (emergency landings) in "
                        + c.reps() + " run(s)");
            }
        }
        if (!findings.isEmpty()) {
            md.paragraph("Where the faults beyond what must hold did harm (the overhead leaves "
                    + "out UAVs that ended in an emergency landing):");
            md.bullets(findings);
        }
        md.bullets(List.of(GPS_NOTE, CLOCK_NOTE, LINK_NOTE));
        List<String> silent = new ArrayList<>();
        for (RobustnessMatrix.Cell c : byFault.getOrDefault("radio-death", List.of())) {
            silent.add("scenario " + c.scenario() + ", UAV " + (long) c.level().level()
                    + " silent: " + String.join("; ", c.notes()));
        }
        if (!silent.isEmpty()) {
            md.paragraph("What the silent partner runs did (first repetition):");
            md.bullets(silent);
        }
        for (Map.Entry<String, List<RobustnessMatrix.Cell>> e : byFault.entrySet()) {
            md.paragraph("## " + e.getKey() + " (level: " + units.get(e.getKey()) + ")");
            List<List<String>> rows = new ArrayList<>();
            for (RobustnessMatrix.Cell c : e.getValue()) {
                rows.add(List.of(RobustnessMatrix.fmt(c.level().level(), 2),
                        Integer.toString(c.scenario()), c.soft() + " / " + c.hard(),
                        RobustnessMatrix.fmt(c.minSeparation(), 1),
                        RobustnessMatrix.fmt(c.meanOverhead(), 1),
                        Integer.toString(c.failures()), Integer.toString(c.unfinished()),
                        Long.toString(c.globalTimeouts())));
            }
            md.table(List.of("level", "scenario", "collisions soft / hard", "min separation "
                    + "(m)", "mean overhead (s)", "deadlock failures", "unfinished runs",
                    "global timeouts"), rows);
            md.figure("robustness-" + e.getKey() + ".svg", e.getKey());
            if (e.getKey().equals("non-cooperative")) {
                md.paragraph("MBCAP assumes every UAV runs it (paper §3): a UAV that sends no "
                        + "beacons is invisible to the others, so the collisions here are the "
                        + "protocol's stated limit, not a fault of this implementation.");
            }
        }
        return md.toString();
    }

    private String scenarios() {
        return String.join(", ", cells.stream().map(c -> Integer.toString(c.scenario()))
                .distinct().toList());
    }

    private static String verdict(boolean ok) {
        return ok ? "**holds**:" : "**FAILS**:";
    }
}
