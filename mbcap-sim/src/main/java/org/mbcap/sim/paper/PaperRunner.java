package org.mbcap.sim.paper;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/** Reproduces the paper's tables and figures named on the command line. */
public final class PaperRunner {

    /** What a run did. */
    public record Outcome(Path markdown, List<String> sections, double wallSeconds,
            double simulatedSeconds, int runs) {

        /** Returns simulated seconds per wall second, all runs together. */
        public double realTimeFactor() {
            return simulatedSeconds / Math.max(wallSeconds, 1e-9);
        }
    }

    /** The repetitions of the two-UAV experiments unless told. */
    public static final int DEFAULT_REPS = PaperContext.DEFAULT_REPS;

    /** The random fleets per size unless told: the paper's 12. */
    public static final int PAPER_FLEET_REPS = PaperContext.PAPER_FLEET_REPS;

    private PaperRunner() {
    }

    /**
     * Reproduces the sections {@code keys} (see {@link PaperCatalogue}) with {@code reps}
     * repetitions of the two-UAV experiments and {@code fleetReps} random fleets per size from
     * {@code seed}, on {@code threads} threads, into {@code out}.
     *
     * @param quick the reduced variant the test suite runs: short missions, coarse grids
     */
    public static Outcome run(List<String> keys, int reps, int fleetReps, long seed,
            boolean quick, int threads, Path out, PrintWriter progress) throws IOException {
        long start = System.nanoTime();
        List<Section> sections = new ArrayList<>();
        try (Runs runs = new Runs(threads, progress)) {
            PaperContext ctx = new PaperContext(reps, fleetReps, seed, quick, runs);
            for (String key : keys) {
                sections.add(PaperCatalogue.produce(key, ctx));
            }
            double wall = (System.nanoTime() - start) / 1e9;
            String summary = String.format(Locale.ROOT, "`paper %s --seed %d%s`: %d "
                    + "repetition(s) of the two-UAV experiments, %d random fleet(s) per size, "
                    + "flown by %s; %d simulation runs, %.0f s of flight simulated in %.1f s of "
                    + "wall time on %d threads (%.0fx real time overall).",
                    String.join(" ", keys), seed, quick ? " --quick" : "", reps, fleetReps,
                    PaperContext.PROFILE.name(), runs.runs(), runs.simulatedSeconds(), wall,
                    threads, runs.simulatedSeconds() / wall);
            if (quick) {
                summary += " The quick variant flies short missions on coarse grids: its "
                        + "figures show that every step runs, not what the paper found, so its "
                        + "verdicts are expected to differ.";
            }
            Path md = PaperReport.write(out, sections, summary);
            if (!quick) {
                ModelFingerprint.record(out);
            }
            progress.print("\r");
            return new Outcome(md, keys, wall, runs.simulatedSeconds(), runs.runs());
        }
    }
}
