package org.mbcap.sim.paper;

import java.util.ArrayList;
import java.util.List;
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

    /** How our risks detected are counted, and why they are about twice the paper's. */
    static final String RISKS_NOTE = "Risks detected: we count every UAV that stops for a "
            + "risk, so an encounter that both UAVs detect counts twice. The paper counts \"the "
            + "number of times the collision-avoidance protocol was enforced\" (§5.4); we read "
            + "that as once per encounter, so the verdicts compare half our count with the "
            + "paper's.";

    /** Why Table 4's small counts differ from the paper's by more than half. */
    static final String SMALL_COUNTS_NOTE = "Collisions and deadlocks are rare events: with 3 "
            + "fleets per size a mean of 0.33 is one event (the paper's 0.08 is one in 12 "
            + "fleets), so differences below about one event per experiment are the noise of "
            + "the repetitions, not of the model; run --reps 12 to compare at the paper's "
            + "sample size.";

    /** Why our MBCAP-i detects more risks, and resolves more of its deadlocks. */
    static final String MBCAP_I_NOTE = "MBCAP-i detects more risks here than in the paper for "
            + "the reason given under Fig. 5a: it predicts the reference's fixed 50 points (25 s)"
            + " at every speed, so it sees encounters earlier and more often. Its deadlocks "
            + "(avoided + failures: of the paper's order) end more often in a solution here; "
            + "both outcomes hinge on the 60 s global timeout racing the passing of the other "
            + "UAVs, and we have not found in the paper or the reference what made the paper's "
            + "MBCAP-i fail more of them.";

    /** Why Table 5's largest overheads are below the paper's. */
    static final String MAX_OVERHEAD_NOTE = "The largest overhead is the worst single UAV of an "
            + "experiment, so it follows that UAV's chain of encounters: ours are lower because "
            + "each stop and resume costs less here (the acceleration noted under Table 1). "
            + "Length overheads come "
            + "only from moving aside (§4.5); ours are a fifth to a third of the paper's, and we "
            + "have not found why (our copter flies straight to the safe spot and back; the "
            + "paper does not describe its detours). The means and extremes of time and length, "
            + "driven by the missions, agree.";

    /** One figure of a table row: ours against the paper's, with an absolute tolerance. */
    record Figure(String name, double ours, double paper, double absoluteTolerance) {
    }

    private Verdicts() {
    }

    /**
     * One verdict for a table row: "close" when every figure is within ±50 % of the paper's or
     * within its absolute tolerance (for counts near zero, where a ratio means nothing), else
     * the figures that differ.
     */
    static String row(List<Figure> figures) {
        List<String> off = new ArrayList<>();
        for (Figure f : figures) {
            if (Double.isNaN(f.paper()) || Double.isNaN(f.ours())) {
                continue;
            }
            double diff = Math.abs(f.ours() - f.paper());
            boolean close = diff <= f.absoluteTolerance()
                    || f.paper() != 0 && diff <= 0.5 * Math.abs(f.paper());
            if (!close) {
                off.add(f.paper() == 0
                        ? String.format(Locale.ROOT, "%s %.2f vs 0", f.name(), f.ours())
                        : String.format(Locale.ROOT, "%s %+.0f %%", f.name(),
                                100 * (f.ours() / f.paper() - 1)));
            }
        }
        return off.isEmpty() ? "close" : "**differs: " + String.join(", ", off) + "**";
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
