package org.mbcap.sim.paper;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/** One-line verdicts comparing a figure of ours with the paper's, and why they differ. */
final class Verdicts {

    /**
     * What Table 1's overheads are against the paper's, with the figures of the run it describes:
     * the median ratio of ours to the paper's over {@code ratios} (one per row with a paper
     * figure) and the acceleration of the profile that flew them.
     */
    static String overheadNote(List<Double> ratios, String profile, double wpAccel) {
        String median = ratios.isEmpty() ? "no row with a paper figure"
                : String.format(Locale.ROOT, "a median %+.0f %% against the paper's over %d rows",
                        100 * (median(ratios) - 1), ratios.size());
        return "Our overheads are " + median + ". The protocol's waits are the paper's (5 s "
                + "stand still, 5 s passing, 1 s checks); the copter is " + profile + ", which "
                + "accelerates along a leg at WPNAV_ACCEL " + Markdown.num(wpAccel, 1)
                + " m/s², the default of the paper's ArduCopter 3.5.7, so each stop and resume "
                + "costs what it cost the paper's SITL.";
    }

    /**
     * How Table 2's wind is modelled, with the figures of the profile that flew it: the most
     * air speed its airframe holds at its ANGLE_MAX.
     */
    static String windNote(String profile, double maxAirSpeed, double angleMaxDeg,
            double wind) {
        return "The virtual copter (" + profile + ") holds at most " + Markdown.num(maxAirSpeed,
                1) + " m/s of air speed at ANGLE_MAX " + Markdown.num(angleMaxDeg, 0) + " deg ("
                + "its SITL airframe's drag), so a " + Markdown.num(wind, 0) + " m/s headwind "
                + (maxAirSpeed > wind ? "leaves it " + Markdown.num(maxAirSpeed - wind, 1)
                        + " m/s of ground speed at most"
                        : "is more than it can fly against: it makes no headway into it")
                + "; the table's Δ says what that does to the protocol's overheads.";
    }

    private static double median(List<Double> xs) {
        List<Double> s = new ArrayList<>(xs);
        s.sort(null);
        int n = s.size();
        return n % 2 == 1 ? s.get(n / 2) : (s.get(n / 2 - 1) + s.get(n / 2)) / 2;
    }

    /** How our risks detected are counted, and why they are about twice the paper's. */
    static final String RISKS_NOTE = "Risks detected: we count every UAV that stops for a "
            + "risk, so an encounter that both UAVs detect counts twice. The paper counts \"the "
            + "number of times the collision-avoidance protocol was enforced\" (§5.4); we read "
            + "that as once per encounter, so the verdicts compare half our count with the "
            + "paper's.";

    /** Why Table 4's small counts differ from the paper's, for {@code fleets} per size. */
    static String smallCountsNote(int fleets) {
        return "Collisions and deadlocks are rare events: with " + fleets + " fleet(s) per size "
                + "a mean of " + Markdown.num(1.0 / fleets, 2) + " is one event (the paper's "
                + "0.08 is one in its 12 fleets), so differences below about one event per "
                + "experiment are the noise of the repetitions, not of the model.";
    }

    /** Why our MBCAP-i detects more risks, and resolves more of its deadlocks. */
    static final String MBCAP_I_NOTE = "MBCAP-i detects more risks here than in the paper for "
            + "the reason given under Fig. 5a: it predicts the reference's fixed 50 points (25 s)"
            + " at every speed, so it sees encounters earlier and more often. Its deadlocks "
            + "(avoided + failures: of the paper's order) end more often in a solution here; "
            + "both outcomes hinge on the 60 s global timeout racing the passing of the other "
            + "UAVs, and we have not found in the paper or the reference what made the paper's "
            + "MBCAP-i fail more of them.";

    /**
     * What Table 5's largest overheads are against the paper's: {@code timeRatio} and
     * {@code lengthRatio} are MBCAP-e's largest time and length overheads over the paper's.
     */
    static String maxOverheadNote(double timeRatio, double lengthRatio) {
        return "The largest overhead is the worst single UAV of an experiment, so it follows "
                + "that UAV's chain of encounters. MBCAP-e's largest time overhead is "
                + Markdown.num(100 * timeRatio, 0) + " % of the paper's and its largest length "
                + "overhead " + Markdown.num(100 * lengthRatio, 0) + " % of the paper's. Length "
                + "overheads come only from moving aside (§4.5); our copter flies straight to "
                + "the safe spot and back, and the paper does not describe its detours.";
    }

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
