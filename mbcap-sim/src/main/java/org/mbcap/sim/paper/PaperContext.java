package org.mbcap.sim.paper;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.mbcap.geo.GeoPoint;
import org.mbcap.sim.copter.GpsErrorModel;
import org.mbcap.sim.copter.VehicleProfile;
import org.mbcap.sim.copter.Wind;
import org.mbcap.sim.radio.ChannelConfig;
import org.mbcap.sim.scenario.Protocol;
import org.mbcap.sim.scenario.RandomFleetSpec;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioException;
import org.mbcap.sim.scenario.ScenarioLoader;
import org.mbcap.sim.scenario.UavSpec;
import org.mbcap.sim.study.StudyResults;

/**
 * What every reproduction shares: the repetitions, the seed, whether it is the quick variant
 * the test suite runs, the paper's numbers, the results of the study's runs once they are
 * flown, and the fleet results that Table 4, Table 5 and Figures 16-19 all use.
 */
final class PaperContext {

    /**
     * The vehicle every reproduction flies: the paper's autopilot, ArduCopter 3.5.7 (paper §5.1;
     * docs/copter-test).
     */
    static final VehicleProfile PROFILE = VehicleProfile.ARDUCOPTER_3_5;

    /** Fleet sizes of paper §5.4. */
    static final List<Integer> FLEET_SIZES = List.of(25, 50, 75, 100);

    /**
     * The random fleets per size the paper flew (§5.4: "each experiment was repeated 12
     * times"), the fleet sections' default.
     */
    static final int PAPER_FLEET_REPS = 12;

    /** The repetitions of the two-UAV experiments unless told, the worst kept. */
    static final int DEFAULT_REPS = 3;

    private final int reps;
    private final int fleetReps;
    private final long seed;
    private final boolean quick;
    private final Optional<StudyResults> results;
    private final PaperReference reference = PaperReference.load();
    private FleetStudy fleets;

    /** A context for listing the runs: no results yet. */
    PaperContext(int reps, int fleetReps, long seed, boolean quick) {
        this(reps, fleetReps, seed, quick, Optional.empty());
    }

    private PaperContext(int reps, int fleetReps, long seed, boolean quick,
            Optional<StudyResults> results) {
        this.reps = reps;
        this.fleetReps = fleetReps;
        this.seed = seed;
        this.quick = quick;
        this.results = results;
    }

    /** Returns this context with the results of the study's runs, to make the sections. */
    PaperContext withResults(StudyResults flown) {
        return new PaperContext(reps, fleetReps, seed, quick, Optional.of(flown));
    }

    /** Returns the repetitions of the two-UAV experiments (Tables 1 and 2). */
    int reps() {
        return reps;
    }

    /** Returns the random fleets per size (Tables 4 and 5, Figs. 16-19). */
    int fleetReps() {
        return fleetReps;
    }

    /** Returns the seeds of the fleets: seed, seed + 1, ... */
    List<Long> fleetSeeds() {
        List<Long> s = new ArrayList<>();
        for (int r = 0; r < fleetReps; r++) {
            s.add(seed + r);
        }
        return s;
    }

    long seed() {
        return seed;
    }

    /** Tells whether this is the reduced variant (short missions, coarse grids). */
    boolean quick() {
        return quick;
    }

    /** Returns what each of {@code runs} kept, in their order, from the recorded results. */
    <T> List<T> results(List<PaperRun<T>> runs) {
        StudyResults r = results.orElseThrow(() -> new IllegalStateException("the paper's "
                + "sections are made from flown runs; this context only lists them"));
        List<T> out = new ArrayList<>(runs.size());
        for (PaperRun<T> run : runs) {
            out.add(r.result(run.id(), run.type()));
        }
        return out;
    }

    PaperReference reference() {
        return reference;
    }

    /** Returns the seeds of the repetitions: seed, seed + 1, ... */
    List<Long> seeds() {
        List<Long> s = new ArrayList<>();
        for (int r = 0; r < reps; r++) {
            s.add(seed + r);
        }
        return s;
    }

    /** Loads paper scenario {@code name} (scenarios/paper/NAME.json, shipped in the jar). */
    Scenario scenario(String name) {
        String resource = "scenarios/" + name + ".json";
        try (InputStream in = PaperContext.class.getResourceAsStream(resource)) {
            if (in == null) {
                throw new IllegalStateException("scenario " + name + " is missing from the jar");
            }
            return ScenarioLoader.parse(Path.of("scenarios/paper/" + name + ".json"),
                    new String(in.readAllBytes(), StandardCharsets.UTF_8));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (ScenarioException e) {
            throw new IllegalStateException("paper scenario " + name + ": " + e.getMessage(), e);
        }
    }

    /** Returns a scenario made of listed UAVs, with the run defaults. */
    static Scenario ofUavs(String name, Protocol protocol, long seed, double timeLimit,
            List<UavSpec> uavs) {
        return new Scenario("paper", name, "", seed, protocol,
                JsonNodeFactory.instance.objectNode(), ScenarioLoader.DEFAULT_ORIGIN, timeLimit,
                0.05, ChannelConfig.defaults(), Wind.CALM, GpsErrorModel.NONE, Map.of(), uavs,
                Optional.empty()).withVehicle(PROFILE);
    }

    /** Returns a random-fleet scenario of paper §5.4.1 with {@code uavs} UAVs. */
    Scenario fleet(int uavs, Protocol protocol, long fleetSeed) {
        RandomFleetSpec p = RandomFleetSpec.paper(uavs);
        RandomFleetSpec spec = quick ? new RandomFleetSpec(uavs, p.areaSide(), p.minDistance(),
                p.segmentMin(), p.segmentMax(), p.alpha(), 12, p.altitude(), p.speed()) : p;
        double limit = 60 + spec.waypoints() * spec.segmentMax() / spec.speed() * 1.5;
        return new Scenario("paper", "fleet-" + uavs, "", fleetSeed, protocol,
                JsonNodeFactory.instance.objectNode(), ScenarioLoader.DEFAULT_ORIGIN, limit, 0.05,
                ChannelConfig.defaults(), Wind.CALM, GpsErrorModel.NONE, Map.of(), List.of(),
                Optional.of(spec)).withVehicle(PROFILE);
    }

    /** Returns the fleet study, read from the results the first time it is asked for. */
    synchronized FleetStudy fleets() {
        if (fleets == null) {
            fleets = FleetStudy.of(this);
        }
        return fleets;
    }

    /** Returns the origin of generated scenarios. */
    static GeoPoint origin() {
        return ScenarioLoader.DEFAULT_ORIGIN;
    }
}
