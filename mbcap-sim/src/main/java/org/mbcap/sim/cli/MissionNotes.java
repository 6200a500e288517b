package org.mbcap.sim.cli;

import java.io.PrintWriter;
import java.util.List;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.UavSpec;

/**
 * Prints what the scenario loader warned about or decided for each UAV (a skipped camera item,
 * the speed a mission that states none flies at, ...) before a run, one line each, a few per
 * UAV and the rest counted: run.json lists them all.
 */
final class MissionNotes {

    /** Lines printed per UAV before the rest is counted. */
    static final int PER_UAV = 4;
    /** UAVs whose notes are printed before the rest is counted. */
    static final int UAVS = 5;

    private MissionNotes() {
    }

    /** Prints the notes of {@code scenario}'s UAVs to {@code out}. */
    static void print(Scenario scenario, PrintWriter out) {
        int shown = 0;
        int more = 0;
        for (UavSpec u : scenario.uavs()) {
            List<String> notes = u.notes();
            if (notes.isEmpty()) {
                continue;
            }
            if (shown == UAVS) {
                more++;
                continue;
            }
            shown++;
            for (String note : notes.subList(0, Math.min(PER_UAV, notes.size()))) {
                out.println("  note: " + note);
            }
            if (notes.size() > PER_UAV) {
                out.println("  note: ... and " + (notes.size() - PER_UAV) + " more for UAV "
                        + u.id() + " (" + skipped(notes) + " items skipped in all; run.json"
                        + " lists every note)");
            }
        }
        if (more > 0) {
            out.println("  note: ... and notes for " + more + " more UAVs in run.json");
        }
    }

    private static long skipped(List<String> notes) {
        return notes.stream().filter(n -> n.contains("moves nothing")).count();
    }
}
