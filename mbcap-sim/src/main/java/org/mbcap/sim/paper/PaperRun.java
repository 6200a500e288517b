package org.mbcap.sim.paper;

import java.util.Objects;
import java.util.concurrent.Callable;
import java.util.function.BiFunction;
import java.util.function.Function;
import org.mbcap.sim.run.RunOptions;
import org.mbcap.sim.run.Simulation;
import org.mbcap.sim.run.SimulationResult;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.study.Flown;
import org.mbcap.sim.study.ResultJson;
import org.mbcap.sim.study.StudyRun;

/**
 * One run a table or figure of the paper needs: an id that names its flight completely (so two
 * sections needing the same flight share one run), what it flies, and what of its result the
 * section keeps, a record of type {@code T} that is recorded as JSON.
 *
 * @param id the run's id in the paper's record scope
 * @param description what it flies, one line
 * @param type the class of what is kept, to read it back
 * @param fly flies the run and returns what is kept
 */
record PaperRun<T>(String id, String description, Class<T> type, Callable<Kept<T>> fly) {

    /** What a run leaves its section, and the simulated time it covered [s]. */
    record Kept<T>(T value, double simulatedSeconds) {
    }

    /** Checks the parts. */
    PaperRun {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(description, "description");
        Objects.requireNonNull(type, "type");
        Objects.requireNonNull(fly, "fly");
    }

    /** A fast-time run of {@code s} with {@code options}, keeping {@code keep} of its result. */
    static <T> PaperRun<T> of(String id, Scenario s, RunOptions options, Class<T> type,
            Function<SimulationResult, T> keep) {
        return withRun(id, describe(s), s, options, type, (sim, r) -> keep.apply(r));
    }

    /**
     * As {@link #of}, described as {@code description}, and {@code keep} also sees the run
     * itself (its fault report).
     */
    static <T> PaperRun<T> withRun(String id, String description, Scenario s,
            RunOptions options, Class<T> type, BiFunction<Simulation, SimulationResult, T> keep) {
        return new PaperRun<>(id, description, type, () -> {
            Simulation sim = new Simulation(s, options);
            SimulationResult r = sim.run();
            return new Kept<>(keep.apply(sim, r), r.simulatedSeconds());
        });
    }

    /** Returns the run as a study's run: what is kept becomes its recorded JSON. */
    StudyRun toStudyRun() {
        return new StudyRun(id, description, () -> {
            Kept<T> k = fly.call();
            return new Flown(ResultJson.toJson(k.value()), k.simulatedSeconds());
        });
    }

    /** Says what a scenario flies: name, protocol, seed, UAVs. */
    static String describe(Scenario s) {
        String uavs = s.randomFleet().map(f -> "a random fleet of " + f.uavs() + " UAVs")
                .orElse(s.uavs().size() + " UAVs");
        return s.name() + ", " + s.protocol().label() + ", seed " + s.seed() + ", " + uavs;
    }
}
