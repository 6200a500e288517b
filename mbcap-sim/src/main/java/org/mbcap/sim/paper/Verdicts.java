package org.mbcap.sim.paper;

import java.util.Locale;

/** One-line verdicts comparing a figure of ours with the paper's, and why they differ. */
final class Verdicts {

    /** Why our two-UAV overheads sit a little below the paper's, when they do. */
    static final String OVERHEAD_NOTE = "Our overheads tend to sit 10-30 % below the paper's: "
            + "the protocol's waits are the paper's (5 s stand still, 5 s passing, 1 s checks), "
            + "but our copter reaches its planned speed at 2.5 m/s² (ArduCopter 4.x) where the "
            + "paper's ArduCopter 3.5.7 SITL accelerated at 1 m/s², so each stop and resume "
            + "costs less time here.";

    /** How Table 2's wind is modelled. */
    static final String WIND_NOTE = "The virtual copter can hold 29 m/s of air speed at "
            + "ANGLE_MAX 45 deg (ArduCopter 3.5.7's default, the paper's), so a 20 m/s "
            + "headwind slows a 10 m/s mission a little, as in the paper; the overheads stay "
            + "those of calm air, as the paper found.";

    private Verdicts() {
    }

    /**
     * Compares overhead {@code ours} with {@code paper} [s] for UAV {@code uav}; {@code outcome}
     * says whether the runs ended in a deadlock.
     */
    static String overhead(double ours, double paper, int uav, Object outcome) {
        if (OverheadTables.failed(outcome)) {
            return "**differs: a deadlock ended in an emergency landing**";
        }
        if (Double.isNaN(paper)) {
            return "no paper value";
        }
        return ratio(ours, paper);
    }

    /** Returns "close" within ±50 %, else "differs by x %". */
    static String ratio(double ours, double paper) {
        if (paper == 0) {
            return ours == 0 ? "same (0)" : String.format(Locale.ROOT, "paper 0, ours %.2f",
                    ours);
        }
        double r = ours / paper;
        String pct = String.format(Locale.ROOT, "%+.0f %%", 100 * (r - 1));
        return Math.abs(r - 1) <= 0.5 ? "close (" + pct + ")" : "**differs (" + pct
                + "), see below**";
    }
}
