package org.mbcap.sim.paper;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.TreeMap;
import java.util.function.Function;
import org.mbcap.log.JsonlEventLog;
import org.mbcap.sim.copter.GpsErrorModel;
import org.mbcap.sim.copter.Wind;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.radio.ChannelConfig;
import org.mbcap.sim.run.RunMetrics;
import org.mbcap.sim.run.RunOptions;
import org.mbcap.sim.run.Simulation;
import org.mbcap.sim.run.SimulationResult;
import org.mbcap.sim.scenario.Protocol;
import org.mbcap.sim.scenario.RandomFleetSpec;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioException;
import org.mbcap.sim.scenario.ScenarioLoader;
import org.mbcap.sim.study.Study;
import org.mbcap.sim.study.StudyDefinition;
import org.mbcap.sim.study.StudyReport;
import org.mbcap.sim.study.StudyResults;
import org.mbcap.sim.study.StudyRun;

/**
 * The safety study of issue 20 ({@code mbcap-sim safety}): {@code none}, MBCAP-e, MBCAP-i and
 * MBCAP-e+ on situations the paper did not fly: 100-UAV random fleets on seeds the paper study
 * does not use, 200 UAVs on 5 x 5 and 10 x 10 km, three- and four-UAV convergences (headings,
 * arrival offsets 0-20 s, every id order), a third UAV parked on the overtaking path, GPS bias
 * 1-5 m on the paper's scenarios 1-5, and a crossing grid. Every case flies under each
 * protocol; the case without protocol is the reference of the overheads. Each run keeps its
 * counts and the causes of its hard collisions, classified from its own event log
 * ({@link SafetyCauses}); {@link SafetyReport} writes safety.md, CSVs and an SVG.
 */
public final class SafetyStudy implements Study {

    /** The study's kind, as {@code study.json} names it. */
    public static final String KIND = "safety";

    /** The protocols compared, the reference first. */
    static final List<Protocol> PROTOCOLS = List.of(Protocol.NONE, Protocol.MBCAP_E,
            Protocol.MBCAP_I, Protocol.MBCAP_E_PLUS);

    /** The fewest 100-UAV fleets the full study flies (issue 20). */
    public static final int MIN_FLEET_SEEDS = 16;

    /** First seed of the 100-UAV fleets; the paper study's fleets use seeds 1-12. */
    static final long FLEET_SEED = 1001;
    /** First seed of the 200-UAV fleets. */
    static final long BIG_FLEET_SEED = 2001;
    /** First seed of the GPS runs; the paper's two-UAV repetitions use 1-3. */
    static final long GPS_SEED = 301;

    /** The parts, in report order: id and what it flies. */
    static final List<String> PARTS = List.of("fleet100", "fleet200-5km", "fleet200-10km",
            "converge", "parked", "gps", "grid");

    private static final String[] PAPER_SCENARIOS = {"s1-perpendicular", "s2-takeover",
        "s3-face-to-face", "s4-angled", "s5-angled-opposite"};

    private final int fleetSeeds;
    private final int bigFleetSeeds;
    private final int gpsSeeds;
    private final boolean quick;

    /** One situation, flown under every protocol. */
    record Case(String part, String id, String description, Function<Protocol, Scenario> flight) {
    }

    /**
     * What one run keeps.
     *
     * @param part the part of the study
     * @param caseId the case within the part (the same under every protocol)
     * @param protocol the protocol's label
     * @param uavs UAVs flown
     * @param soft every soft event (below 5 m)
     * @param hard every hard event (below 4 m)
     * @param softWithoutLanding soft events without a landing UAV (the paper's way)
     * @param hardWithoutLanding hard events without a landing UAV (the paper's way)
     * @param deadlockFailures global timeouts that ended in a landing
     * @param emergencyLandings UAVs that ended in Emergency land
     * @param risks risks detected (stops)
     * @param unfinished UAVs that did not finish their mission
     * @param minSeparation closest two airborne UAVs came [m]; null if never near
     * @param flightTimes the flight time of each UAV that finished [s], by id
     * @param causes hard collisions by {@link SafetyCauses.Cause#key()}
     */
    public record Result(String part, String caseId, String protocol, int uavs, long soft,
            long hard, long softWithoutLanding, long hardWithoutLanding, int deadlockFailures,
            int emergencyLandings, int risks, int unfinished, Double minSeparation,
            Map<Long, Double> flightTimes, Map<String, Integer> causes) {
    }

    private SafetyStudy(int fleetSeeds, int bigFleetSeeds, int gpsSeeds, boolean quick) {
        if (!quick && fleetSeeds < MIN_FLEET_SEEDS) {
            throw new IllegalArgumentException("--fleet-seeds must be >= " + MIN_FLEET_SEEDS
                    + " (issue 20), was " + fleetSeeds);
        }
        if (fleetSeeds < 1 || bigFleetSeeds < 1 || gpsSeeds < 1) {
            throw new IllegalArgumentException("seed counts must be >= 1");
        }
        this.fleetSeeds = fleetSeeds;
        this.bigFleetSeeds = bigFleetSeeds;
        this.gpsSeeds = gpsSeeds;
        this.quick = quick;
    }

    /**
     * The study with {@code fleetSeeds} 100-UAV fleets, {@code bigFleetSeeds} fleets of 200 UAVs
     * on each area and {@code gpsSeeds} seeds a GPS level.
     *
     * @param quick small fleets and one case a part, for tests
     */
    public static SafetyStudy of(int fleetSeeds, int bigFleetSeeds, int gpsSeeds,
            boolean quick) {
        return new SafetyStudy(fleetSeeds, bigFleetSeeds, gpsSeeds, quick);
    }

    /** Rebuilds the study {@link #definition()} describes. */
    public static SafetyStudy of(StudyDefinition d) {
        ObjectNode a = d.arguments();
        return new SafetyStudy(a.path("fleetSeeds").asInt(), a.path("bigFleetSeeds").asInt(),
                a.path("gpsSeeds").asInt(), a.path("quick").asBoolean());
    }

    @Override
    public StudyDefinition definition() {
        ObjectNode a = JsonNodeFactory.instance.objectNode();
        a.put("fleetSeeds", fleetSeeds);
        a.put("bigFleetSeeds", bigFleetSeeds);
        a.put("gpsSeeds", gpsSeeds);
        a.put("quick", quick);
        return new StudyDefinition(KIND, a, title());
    }

    /** How the study is started. */
    String title() {
        return String.format(Locale.ROOT, "safety --fleet-seeds %d --big-fleet-seeds %d "
                + "--gps-seeds %d%s", fleetSeeds, bigFleetSeeds, gpsSeeds,
                quick ? " --quick" : "");
    }

    boolean quick() {
        return quick;
    }

    /** Returns every case, part by part, in a stable order. */
    List<Case> cases() {
        List<Case> out = new ArrayList<>();
        int fleetUavs = quick ? 10 : 100;
        int bigUavs = quick ? 16 : 200;
        for (int k = 0; k < fleetSeeds; k++) {
            long seed = FLEET_SEED + k;
            out.add(new Case("fleet100", "seed" + seed, fleetUavs + " UAVs on "
                    + (quick ? "1.5 x 1.5" : "5 x 5") + " km, seed " + seed,
                    p -> fleet(fleetUavs, quick ? 1500 : 5000, p, seed)));
        }
        for (int side : new int[] {5, 10}) {
            for (int k = 0; k < bigFleetSeeds; k++) {
                long seed = BIG_FLEET_SEED + k;
                double metres = quick ? side * 300 : side * 1000;
                out.add(new Case("fleet200-" + side + "km", "seed" + seed, bigUavs + " UAVs on "
                        + Markdown.num(metres / 1000, 1) + " km square, seed " + seed,
                        p -> fleet(bigUavs, metres, p, seed)));
            }
        }
        converge(out);
        parked(out);
        gps(out);
        for (int pairs : quick ? new int[] {5} : new int[] {5, 25, 100}) {
            out.add(new Case("grid", "pairs" + pairs, 2 * pairs + " UAVs: " + pairs
                    + " pairs crossing at 90, 180, 45 and 135 degrees, 1 km apart",
                    p -> grid(pairs, p)));
        }
        return out;
    }

    @Override
    public List<StudyRun> runs() {
        return paperRuns().stream().map(PaperRun::toStudyRun).toList();
    }

    /** The runs: every case under every protocol. */
    List<PaperRun<Result>> paperRuns() {
        List<PaperRun<Result>> runs = new ArrayList<>();
        for (Case c : cases()) {
            for (Protocol p : PROTOCOLS) {
                runs.add(new PaperRun<>(runId(c, p), c.part() + ": " + c.description() + ", "
                        + p.label(), Result.class, () -> fly(c, p)));
            }
        }
        return runs;
    }

    /** The id of case {@code c} flown with {@code p}. */
    String runId(Case c, Protocol p) {
        return (quick ? "quick." : "") + c.part() + "." + c.id() + "." + p.label();
    }

    @Override
    public StudyReport write(StudyResults results, Path out) throws IOException {
        List<Result> kept = new ArrayList<>();
        for (PaperRun<Result> r : paperRuns()) {
            kept.add(results.result(r.id(), Result.class));
        }
        return SafetyReport.write(this, kept, out);
    }

    private static PaperRun.Kept<Result> fly(Case c, Protocol p) throws IOException {
        Scenario s = c.flight().apply(p);
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        boolean on = p != Protocol.NONE;
        Optional<JsonlEventLog> log = on ? Optional.of(new JsonlEventLog(bytes, 0,
                JsonlEventLog.Flush.BUFFERED)) : Optional.empty();
        SimulationResult r = new Simulation(s, new RunOptions(0, false, log, Optional.empty(),
                () -> false)).run();
        List<JsonNode> lines = new ArrayList<>();
        if (log.isPresent()) {
            log.get().close();
            for (String line : bytes.toString(StandardCharsets.UTF_8).split("\n")) {
                if (!line.isBlank()) {
                    lines.add(ResultJsonLines.parse(line));
                }
            }
        } else {
            // Without protocol there is no log to keep; the collisions are still classified.
            for (var e : r.collisions()) {
                ObjectNode l = JsonNodeFactory.instance.objectNode();
                l.put("t", e.end());
                l.put("uav", e.uavA());
                l.put("event", "collision");
                l.put("other", e.uavB());
                l.put("severity", e.severity().name());
                l.put("start", e.start());
                l.put("landing", e.involvesLanding());
                lines.add(l);
            }
        }
        Map<String, Integer> causes = new TreeMap<>();
        for (SafetyCauses.Classified k : SafetyCauses.classify(lines, on)) {
            causes.merge(k.cause().key(), 1, Integer::sum);
        }
        RunMetrics.Fleet f = RunMetrics.of(r).fleet();
        Map<Long, Double> times = new TreeMap<>();
        int unfinished = 0;
        for (SimUav u : r.uavs()) {
            if (Double.isNaN(u.finishedAt())) {
                unfinished++;
            } else {
                times.put(u.id(), u.finishedAt() - u.takeoffAt());
            }
        }
        return new PaperRun.Kept<>(new Result(c.part(), c.id(), p.label(), f.uavs(),
                f.softCollisions(), f.hardCollisions(), f.softCollisionsWithoutLanding(),
                f.hardCollisionsWithoutLanding(), f.deadlocksFailed(), f.emergencyLandings(),
                f.risksDetected(), unfinished, f.minSeparation(), times, causes),
                r.simulatedSeconds());
    }

    /** Reads one event-log line. */
    private static final class ResultJsonLines {
        private static final com.fasterxml.jackson.databind.ObjectMapper JSON =
                new com.fasterxml.jackson.databind.ObjectMapper();

        static JsonNode parse(String line) throws IOException {
            return JSON.readTree(line);
        }
    }

    // ---- the cases ------------------------------------------------------------------------

    /** A random fleet of Algorithms 1-2 with {@code uavs} UAVs on a square of {@code side} m. */
    private Scenario fleet(int uavs, double side, Protocol p, long seed) {
        RandomFleetSpec b = RandomFleetSpec.paper(uavs);
        RandomFleetSpec spec = new RandomFleetSpec(uavs, side, b.minDistance(), b.segmentMin(),
                b.segmentMax(), b.alpha(), quick ? 4 : b.waypoints(), b.altitude(), b.speed());
        double limit = 60 + spec.waypoints() * spec.segmentMax() / spec.speed() * 1.5;
        return new Scenario("safety", "fleet-" + uavs, "", seed, p,
                JsonNodeFactory.instance.objectNode(), ScenarioLoader.DEFAULT_ORIGIN, limit,
                0.05, ChannelConfig.defaults(), Wind.CALM, GpsErrorModel.NONE, Map.of(),
                List.of(), Optional.of(spec)).withVehicle(PaperContext.PROFILE);
    }

    /** A UAV of a listed scenario: id, speed, start delay, end, waypoints (east, north). */
    record Plan(long id, double speed, double delay, String end, double[][] waypoints) {
    }

    /** A scenario of listed UAVs, as a scenario file would give it. */
    static Scenario listed(String name, Protocol p, long seed, double timeLimit,
            List<Plan> plans) {
        ObjectNode s = JsonNodeFactory.instance.objectNode();
        s.put("name", name);
        s.put("seed", seed);
        s.put("protocol", p.label());
        s.put("altitude", 20);
        s.put("timeLimit", timeLimit);
        ArrayNode uavs = s.putArray("uavs");
        for (Plan plan : plans) {
            ObjectNode u = uavs.addObject();
            u.put("id", plan.id());
            u.put("speed", plan.speed());
            u.put("startDelay", plan.delay());
            u.put("end", plan.end());
            ArrayNode w = u.putArray("waypoints");
            for (double[] e : plan.waypoints()) {
                w.addObject().put("east", round(e[0])).put("north", round(e[1]));
            }
        }
        try {
            return ScenarioLoader.parse(Path.of(name + ".json"), s.toString())
                    .withVehicle(PaperContext.PROFILE);
        } catch (ScenarioException e) {
            throw new IllegalStateException("safety scenario " + name + ": " + e.getMessage(), e);
        }
    }

    private static double round(double v) {
        return Math.round(v * 1000) / 1000.0;
    }

    /** Heading families: the directions the UAVs come from [deg]. */
    private static final Map<String, int[]> FAMILIES = Map.of("3x120", new int[] {0, 120, 240},
            "3x90", new int[] {0, 90, 180}, "3x45", new int[] {0, 45, 90},
            "4x90", new int[] {0, 90, 180, 270}, "4x60", new int[] {0, 60, 180, 240});

    private void converge(List<Case> out) {
        List<String> families = quick ? List.of("3x120", "4x90")
                : List.of("3x120", "3x90", "3x45", "4x90", "4x60");
        int[] spreads = quick ? new int[] {0} : new int[] {0, 5, 10, 20};
        for (String family : families) {
            int[] headings = FAMILIES.get(family);
            List<int[]> orders = permutations(headings.length);
            if (quick) {
                orders = orders.subList(0, family.startsWith("3") ? 2 : 1);
            }
            for (int spread : spreads) {
                for (int[] order : orders) {
                    StringBuilder ids = new StringBuilder();
                    for (int id : order) {
                        ids.append(id);
                    }
                    String id = family + ".dt" + spread + ".ids" + ids;
                    out.add(new Case("converge", id, headings.length + " UAVs from "
                            + java.util.Arrays.toString(headings) + " deg, arrivals spread over "
                            + spread + " s, ids " + ids + " by heading",
                            p -> convergence(id, headings, spread, order, p)));
                }
            }
        }
    }

    /**
     * UAV {@code order[k]} comes from heading {@code headings[k]}, 200 m out, through the
     * common point to 200 m beyond, at 10 m/s, arriving {@code k * spread / (n - 1)} s after the
     * first.
     */
    private static Scenario convergence(String id, int[] headings, int spread, int[] order,
            Protocol p) {
        int n = headings.length;
        List<Plan> plans = new ArrayList<>();
        for (int k = 0; k < n; k++) {
            double h = Math.toRadians(headings[k]);
            double cx = Math.cos(h);
            double cy = Math.sin(h);
            plans.add(new Plan(order[k], 10, (double) k * spread / (n - 1), "land",
                    new double[][] {{200 * cx, 200 * cy}, {-200 * cx, -200 * cy}}));
        }
        plans.sort(java.util.Comparator.comparingLong(Plan::id));
        return listed("converge-" + id, p, 1, 400, plans);
    }

    /** Every ordering of ids 1..n. */
    static List<int[]> permutations(int n) {
        List<int[]> out = new ArrayList<>();
        permute(new int[n], new boolean[n + 1], 0, out);
        return out;
    }

    private static void permute(int[] a, boolean[] used, int k, List<int[]> out) {
        if (k == a.length) {
            out.add(a.clone());
            return;
        }
        for (int v = 1; v <= a.length; v++) {
            if (!used[v]) {
                used[v] = true;
                a[k] = v;
                permute(a, used, k + 1, out);
                used[v] = false;
            }
        }
    }

    private void parked(List<Case> out) {
        List<String> bases = quick ? List.of("face") : List.of("face", "cross");
        int[] distances = quick ? new int[] {40} : new int[] {20, 40, 70, 100};
        int[] laterals = quick ? new int[] {0} : new int[] {0, 5};
        List<String> places = quick ? List.of("low") : List.of("low", "mid", "high");
        for (String base : bases) {
            for (int d : distances) {
                for (int lat : laterals) {
                    for (String place : places) {
                        String id = base + ".d" + d + ".lat" + lat + ".parked-" + place;
                        out.add(new Case("parked", id, (base.equals("face") ? "face to face"
                                : "crossing") + ", a UAV hovering " + d + " m on along the "
                                + "overtaker's path, " + lat + " m aside, with the "
                                + (place.equals("mid") ? "middle" : place + "est") + " id",
                                p -> parked(id, base, d, lat, place, p)));
                    }
                }
            }
        }
    }

    /**
     * Two UAVs meet face to face (or crossing) 200 m from their starts; a third hovers at its
     * mission end ({@code "end": "hold"}) {@code d} m past the meeting point on the path of the
     * pair's higher id (the one that overtakes), {@code lateral} m aside.
     */
    private static Scenario parked(String id, String base, int d, int lateral, String place,
            Protocol p) {
        long a;
        long b;
        long c;
        switch (place) {
            case "low" -> {
                c = 1;
                a = 2;
                b = 3;
            }
            case "mid" -> {
                a = 1;
                c = 2;
                b = 3;
            }
            default -> {
                a = 1;
                b = 2;
                c = 3;
            }
        }
        double[][] pathA = {{-200, 0}, {200, 0}};
        double[][] pathB = base.equals("face") ? new double[][] {{200, 0}, {-200, 0}}
                : new double[][] {{0, -200}, {0, 200}};
        double[][] over = b > a ? pathB : pathA;
        double dx = Math.signum(over[1][0] - over[0][0]);
        double dy = Math.signum(over[1][1] - over[0][1]);
        double px = dx * d - dy * lateral;
        double py = dy * d + dx * lateral;
        List<Plan> plans = new ArrayList<>(List.of(new Plan(a, 10, 0, "land", pathA),
                new Plan(b, 10, 0, "land", pathB), new Plan(c, 5, 0, "hold",
                        new double[][] {{px, py}, {px + 1, py}})));
        plans.sort(java.util.Comparator.comparingLong(Plan::id));
        return listed("parked-" + id, p, 1, 300, plans);
    }

    private void gps(List<Case> out) {
        String[] names = quick ? new String[] {"s1-perpendicular"} : PAPER_SCENARIOS;
        double[] levels = quick ? new double[] {3} : new double[] {0, 1, 2, 3, 4, 5};
        for (String name : names) {
            for (double m : levels) {
                for (int k = 0; k < gpsSeeds; k++) {
                    long seed = GPS_SEED + k;
                    String id = name + ".bias" + (int) m + ".seed" + seed;
                    out.add(new Case("gps", id, "paper " + name + ", GPS bias σ " + (int) m
                            + " m (noise 0.5 m), seed " + seed, p -> paperScenario(name)
                                    .withProtocol(p).withSeed(seed).withGpsError(m == 0
                                            ? GpsErrorModel.NONE : GpsErrorModel.of(m, 0.5))));
                }
            }
        }
    }

    private static PaperContext context;

    private static synchronized Scenario paperScenario(String name) {
        if (context == null) {
            context = new PaperContext(1, 1, 1, false);
        }
        return context.scenario(name);
    }

    /**
     * {@code pairs} pairs on a square grid 1 km apart; in each cell one UAV flies east through
     * the cell's centre and the other crosses it at 90, 180, 45 or 135 degrees (by cell),
     * 150 m either side, at 10 m/s; ids 2k + 1 and 2k + 2.
     */
    private static Scenario grid(int pairs, Protocol p) {
        int side = (int) Math.ceil(Math.sqrt(pairs));
        int[] angles = {90, 180, 45, 135};
        List<Plan> plans = new ArrayList<>();
        for (int k = 0; k < pairs; k++) {
            double cx = (k % side) * 1000.0;
            double cy = (k / side) * 1000.0;
            double a = Math.toRadians(angles[k % angles.length]);
            plans.add(new Plan(2L * k + 1, 10, 0, "land", new double[][] {{cx - 150, cy},
                {cx + 150, cy}}));
            plans.add(new Plan(2L * k + 2, 10, 0, "land", new double[][] {
                {cx - 150 * Math.cos(a), cy - 150 * Math.sin(a)},
                {cx + 150 * Math.cos(a), cy + 150 * Math.sin(a)}}));
        }
        return listed("grid-" + pairs, p, 1, 300, plans);
    }

    /** The sizes of the parts, for the report. */
    String sizes() {
        Map<String, Integer> n = new TreeMap<>();
        for (Case c : cases()) {
            n.merge(c.part(), 1, Integer::sum);
        }
        List<String> s = new ArrayList<>();
        for (String part : PARTS) {
            s.add(part + " " + n.getOrDefault(part, 0));
        }
        return String.join(", ", s);
    }
}
