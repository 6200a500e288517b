package org.mbcap.sim.scenario;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.json.JsonMapper;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.Set;
import java.util.TreeMap;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.mission.Mission;
import org.mbcap.mission.MissionCommand;
import org.mbcap.mission.MissionFiles;
import org.mbcap.mission.MissionFormatException;
import org.mbcap.mission.MissionFrame;
import org.mbcap.mission.MissionItem;
import org.mbcap.mission.MissionReadOptions;
import org.mbcap.protocol.MbcapParamsJson;
import org.mbcap.sim.copter.GpsErrorModel;
import org.mbcap.sim.copter.VehicleProfile;
import org.mbcap.sim.copter.VirtualCopter;
import org.mbcap.sim.copter.Wind;
import org.mbcap.sim.radio.ChannelConfig;
import org.mbcap.sim.radio.RangeModel;

/**
 * Reads and validates scenario files (scenarios/README.md): every rule is checked before a
 * run starts, and a rejection names the file, the field and the reason. Mission files are
 * resolved against the scenario's folder.
 */
public final class ScenarioLoader {

    /**
     * Where inline waypoints are measured from unless the scenario says or a mission file gives
     * a home: UPV, Valencia.
     */
    public static final GeoPoint DEFAULT_ORIGIN = new GeoPoint(39.482594, -0.346265, 0);

    /**
     * The speed of a mission that states none [m/s]: ArduCopter 3.5.7's WPNAV_SPEED default
     * (mavlink-notes §2.7), the paper's copters, and the deployment jar's plannedSpeed.
     */
    public static final double DEFAULT_SPEED = 5.0;

    /** The fastest the virtual copter flies [m/s] (CopterConfig's WPNAV_SPEED range). */
    private static final double MAX_SPEED = 15.0;

    private static final ObjectMapper JSON = JsonMapper.builder()
            .enable(JsonParser.Feature.STRICT_DUPLICATE_DETECTION).build();

    private ScenarioLoader() {
    }

    /** The largest scenario file read [bytes]: the paper's are 2-30 kB. */
    public static final long MAX_FILE_BYTES = 16L << 20;

    /** Reads the scenario in {@code file}. */
    public static Scenario load(Path file) throws ScenarioException {
        String text;
        try {
            // A device or a huge file is refused before it is read: a 200 MB scenario took
            // 6.5 GB of heap, run /dev/zero read forever (issue 23, item 10).
            if (Files.exists(file) && !Files.isRegularFile(file)) {
                throw new ScenarioException(file, "", "not a regular file");
            }
            if (Files.exists(file) && Files.size(file) > MAX_FILE_BYTES) {
                throw new ScenarioException(file, "", Files.size(file) + " bytes, more than "
                        + "the " + MAX_FILE_BYTES + " a scenario may have (missions go in "
                        + "mission files, a random fleet in \"randomFleet\")");
            }
            text = Files.readString(file);
        } catch (NoSuchFileException e) {
            throw new ScenarioException(file, "", "no such file");
        } catch (IOException e) {
            throw new ScenarioException(file, "", "cannot read: " + e.getMessage());
        }
        return parse(file, text);
    }

    /** Parses scenario {@code text}, naming {@code file} in errors and resolving against it. */
    public static Scenario parse(Path file, String text) throws ScenarioException {
        JsonNode root;
        try {
            root = JSON.readTree(text);
        } catch (JsonProcessingException e) {
            JsonLocation at = e.getLocation();
            String where = at == null ? "" : "line " + at.getLineNr() + ", column "
                    + at.getColumnNr() + ": ";
            throw new ScenarioException(file, "", where + "not valid JSON: "
                    + e.getOriginalMessage());
        }
        return fromTree(file, root);
    }

    private static Scenario fromTree(Path file, JsonNode root) throws ScenarioException {
        JsonFields f = new JsonFields(file, "", root);
        f.allowOnly("name", "description", "seed", "protocol", "params", "origin", "altitude",
                "timeLimit", "physicsStep", "channel", "wind", "gpsError", "vehicle", "copter",
                "uavs", "randomFleet", "faults", "beaconAuth");
        String name = f.requiredText("name");
        if (!name.matches("[A-Za-z0-9._-]+")) {
            throw f.fail("name", "use letters, digits, '.', '_' and '-' only (it names files)");
        }
        String description = f.text("description", "");
        long seed = f.integer("seed", 1);
        Protocol protocol = Protocol.parse(f.text("protocol", "mbcap-e")).orElseThrow(() ->
                f.fail("protocol", "must be mbcap-e, mbcap-i or none"));
        ObjectNode overrides = paramOverrides(f);
        Optional<GeoPoint> givenOrigin = origin(f);
        double altitude = f.number("altitude", 30, 1, 500, " m");
        double timeLimit = f.number("timeLimit", 3600, 1, 30 * 86_400, " s");
        double physicsStep = f.number("physicsStep", 0.05, 0.005, 0.1, " s");
        ChannelConfig channel = channel(f);
        Wind wind = wind(f);
        GpsErrorModel gps = gps(f);
        String vehicleName = f.text("vehicle", VehicleProfile.DEFAULT.name());
        VehicleProfile vehicle = VehicleProfile.byName(vehicleName).orElseThrow(() ->
                f.fail("vehicle", "must be one of " + VehicleProfile.names() + ", was '"
                        + vehicleName + "'"));
        Map<String, Double> copter = copterParams(f, vehicle);
        boolean listed = f.has("uavs");
        boolean random = f.has("randomFleet");
        if (listed == random) {
            throw f.fail("", "give either \"uavs\" (a list) or \"randomFleet\", not "
                    + (listed ? "both" : "neither"));
        }
        Listed fleetOf = listed ? uavs(f, file, givenOrigin, altitude)
                : new Listed(List.of(), givenOrigin.orElse(DEFAULT_ORIGIN));
        List<UavSpec> uavs = fleetOf.uavs();
        GeoPoint origin = fleetOf.origin();
        Optional<RandomFleetSpec> fleet = random ? Optional.of(randomFleet(f)) : Optional.empty();
        FaultSpec faults = FaultFields.faults(f);
        BeaconAuthSpec auth = FaultFields.beaconAuth(f);
        return new Scenario(file.toString(), name, description, seed, protocol, overrides,
                origin, timeLimit, physicsStep, channel, wind, gps, copter, uavs, fleet, faults,
                auth, vehicle);
    }

    private static ObjectNode paramOverrides(JsonFields f) throws ScenarioException {
        Optional<JsonFields> p = f.object("params");
        if (p.isEmpty()) {
            return JsonNodeFactory.instance.objectNode();
        }
        ObjectNode overrides = (ObjectNode) p.get().node();
        for (var preset : List.of(org.mbcap.protocol.MbcapParams.MBCAP_E,
                org.mbcap.protocol.MbcapParams.MBCAP_I)) {
            try {
                MbcapParamsJson.withOverrides(preset, overrides);
            } catch (IllegalArgumentException e) {
                throw f.fail("params", e.getMessage());
            }
        }
        return overrides;
    }

    private static Optional<GeoPoint> origin(JsonFields f) throws ScenarioException {
        Optional<JsonFields> o = f.object("origin");
        if (o.isEmpty()) {
            return Optional.empty();
        }
        JsonFields g = o.get();
        g.allowOnly("lat", "lon", "alt");
        return Optional.of(new GeoPoint(g.requiredNumber("lat", -80, 84, " deg"),
                g.requiredNumber("lon", -180, 180, " deg"), g.number("alt", 0, -500, 9000,
                        " m")));
    }

    private static ChannelConfig channel(JsonFields f) throws ScenarioException {
        ChannelConfig c = ChannelConfig.defaults();
        Optional<JsonFields> o = f.object("channel");
        if (o.isEmpty()) {
            return c;
        }
        JsonFields g = o.get();
        g.allowOnly("model", "range", "carrierSense", "collisionDetection",
                "perPairPerSecond");
        String model = g.text("model", "fixed-range");
        RangeModel rm = switch (model.toLowerCase(Locale.ROOT)) {
            case "fixed-range" -> RangeModel.FIXED_RANGE;
            case "unrestricted" -> RangeModel.UNRESTRICTED;
            case "wifi-5ghz" -> RangeModel.WIFI_5GHZ;
            default -> throw g.fail("model", "must be fixed-range, unrestricted or wifi-5ghz, "
                    + "was " + model);
        };
        c = c.withRangeModel(rm);
        if (g.has("range")) {
            if (rm != RangeModel.FIXED_RANGE) {
                throw g.fail("range", "applies to the fixed-range model only");
            }
            c = c.withFixedRange(g.number("range", 800, 1, 1499, " m"));
        }
        return c.withCarrierSense(g.bool("carrierSense", true))
                .withCollisionDetection(g.bool("collisionDetection", true))
                .withPerPairPerSecond(g.bool("perPairPerSecond", false));
    }

    private static Wind wind(JsonFields f) throws ScenarioException {
        Optional<JsonFields> o = f.object("wind");
        if (o.isEmpty()) {
            return Wind.CALM;
        }
        JsonFields g = o.get();
        g.allowOnly("from", "speed");
        return new Wind(g.number("from", 0, 0, 360, " deg"), g.number("speed", 0, 0, 40,
                " m/s"));
    }

    private static GpsErrorModel gps(JsonFields f) throws ScenarioException {
        Optional<JsonFields> o = f.object("gpsError");
        if (o.isEmpty()) {
            return GpsErrorModel.NONE;
        }
        JsonFields g = o.get();
        g.allowOnly("bias", "noise", "drift");
        return new GpsErrorModel(g.number("bias", 0, 0, 50, " m"), g.number("noise", 0, 0, 50,
                " m"), g.number("drift", 0, 0, 10, " m/sqrt(s)"));
    }

    /**
     * ArduPilot parameters for every copter, checked by setting them on a test copter of the
     * scenario's vehicle profile (each ArduCopter generation has its own names).
     */
    private static Map<String, Double> copterParams(JsonFields f, VehicleProfile vehicle)
            throws ScenarioException {
        Optional<JsonFields> o = f.object("copter");
        if (o.isEmpty()) {
            return Map.of();
        }
        JsonFields g = o.get();
        List<String> known = new ArrayList<>(VirtualCopter.paramNames(vehicle));
        known.removeIf(n -> n.startsWith("SIM_WIND"));  // the scenario's wind says that
        g.allowOnly(known.toArray(String[]::new));
        Map<String, Double> out = new TreeMap<>();
        VirtualCopter probe = CopterParams.probe(vehicle);
        for (String name : known) {
            if (g.has(name)) {
                double v = g.number(name, 0, -1e9, 1e9, "");
                if (!probe.setParam(name, v)) {
                    throw g.fail(name, "the virtual copter refuses " + v);
                }
                out.put(name, v);
            }
        }
        return out;
    }

    private static RandomFleetSpec randomFleet(JsonFields f) throws ScenarioException {
        JsonFields g = f.object("randomFleet").orElseThrow();
        g.allowOnly("uavs", "areaSide", "minDistance", "segmentMin", "segmentMax", "alpha",
                "waypoints", "altitude", "speed");
        long n = g.integer("uavs", 25);
        if (n < 1 || n > 100_000) {
            throw g.fail("uavs", "must be within 1-100000, was " + n);
        }
        RandomFleetSpec d = RandomFleetSpec.paper(1);  // the paper's values as defaults
        long wps = g.integer("waypoints", d.waypoints());
        if (wps < 2 || wps > 10_000) {
            throw g.fail("waypoints", "must be within 2-10000, was " + wps);
        }
        try {
            return new RandomFleetSpec((int) n, g.number("areaSide", d.areaSide(), 100, 1e6,
                    " m"), g.number("minDistance", d.minDistance(), 0, 1e5, " m"),
                    g.number("segmentMin", d.segmentMin(), 1, 1e5, " m"),
                    g.number("segmentMax", d.segmentMax(), 1, 1e5, " m"),
                    g.number("alpha", d.alpha(), 0, 1, ""), (int) wps,
                    g.number("altitude", d.altitude(), 1, 500, " m"),
                    g.number("speed", d.speed(), 0.5, 15, " m/s"));
        } catch (IllegalArgumentException e) {
            throw g.fail("", e.getMessage());
        }
    }

    /** The listed UAVs and the run's origin, given or taken from the first mission. */
    private record Listed(List<UavSpec> uavs, GeoPoint origin) {
    }

    /** One listed UAV once its fields and mission file are read. */
    private record Entry(JsonFields fields, long id, Optional<Mission> file, String source,
            OptionalDouble guided) {
    }

    private static Listed uavs(JsonFields f, Path file, Optional<GeoPoint> givenOrigin,
            double altitude) throws ScenarioException {
        List<Entry> entries = new ArrayList<>();
        Set<Long> ids = new HashSet<>();
        List<JsonNode> nodes = f.array("uavs");
        for (int i = 0; i < nodes.size(); i++) {
            JsonFields u = new JsonFields(file, "uavs[" + i + "]", nodes.get(i));
            u.allowOnly("id", "speed", "mission", "waypoints", "startDelay", "end",
                    "guidedTakeoff");
            if (!u.has("id")) {
                throw u.fail("id", "is required");
            }
            long id = u.integer("id", 0);
            if (id < 0) {
                throw u.fail("id", "must be >= 0, was " + id);
            }
            if (!ids.add(id)) {
                throw u.fail("id", "UAV " + id + " is listed twice");
            }
            if (u.has("mission") == u.has("waypoints")) {
                throw u.fail("", "give either \"mission\" (a file) or \"waypoints\", not "
                        + (u.has("mission") ? "both" : "neither"));
            }
            OptionalDouble guided = u.has("guidedTakeoff")
                    ? OptionalDouble.of(u.number("guidedTakeoff", 10, 1, 500, " m"))
                    : OptionalDouble.empty();
            if (u.has("mission")) {
                Path missionFile = resolve(file, u.requiredText("mission"));
                try {
                    Mission mission = MissionFiles.read(missionFile,
                            MissionReadOptions.DEFAULTS.withGuidedTakeoff(guided.isPresent()));
                    entries.add(new Entry(u, id, Optional.of(mission), missionFile.toString(),
                            guided));
                } catch (MissionFormatException e) {
                    throw u.fail("mission", e.getMessage());
                }
            } else {
                entries.add(new Entry(u, id, Optional.empty(), "inline", guided));
            }
        }
        List<String> originNote = new ArrayList<>();
        GeoPoint origin = givenOrigin.orElseGet(() -> originOf(entries, originNote));
        UtmProjection projection = UtmProjection.forHome(origin);
        List<UavSpec> out = new ArrayList<>();
        for (Entry e : entries) {
            JsonFields u = e.fields();
            List<String> notes = new ArrayList<>(originNote);
            originNote.clear();
            Mission mission;
            if (e.file().isPresent()) {
                notes.addAll(e.file().get().warnings());
                mission = withEnd(u, e.file().get(), notes);
            } else {
                mission = inlineMission(u, projection, origin, altitude);
            }
            double speed = speed(u, mission, notes);
            notes.addAll(speedChanges(u, mission));
            out.add(new UavSpec(e.id(), speed, mission, e.source(), u.number("startDelay", 0, 0,
                    86_400, " s"), e.guided(), notes));
        }
        return new Listed(out, origin);
    }

    /**
     * Returns the home of the first listed mission file, so that a file from anywhere on Earth
     * flies as it is; the default origin when every UAV flies inline waypoints.
     */
    private static GeoPoint originOf(List<Entry> entries, List<String> note) {
        for (Entry e : entries) {
            if (e.file().isPresent()) {
                Mission m = e.file().get();
                GeoPoint home = m.home().orElseGet(() -> {
                    GeoPoint first = m.items().get(0).position();
                    return new GeoPoint(first.latitudeDeg(), first.longitudeDeg(), 0);
                });
                note.add(e.fields().path() + ": no \"origin\" given; the run's origin is this"
                        + " mission's home, " + String.format(Locale.ROOT, "%.7f, %.7f, %.1f m",
                        home.latitudeDeg(), home.longitudeDeg(), home.altitude()));
                return home;
            }
        }
        return DEFAULT_ORIGIN;
    }

    /**
     * Applies "end" to a mission file: a mission that ends in the air lands there ("land", the
     * default, as the deployment jar and ArduSim end an experiment), returns home ("rtl") or
     * holds in AUTO as ArduCopter does ("hold"). A file that ends on the ground keeps its end.
     */
    private static Mission withEnd(JsonFields u, Mission mission, List<String> notes)
            throws ScenarioException {
        String end = u.text("end", "land");
        if (!end.equals("land") && !end.equals("rtl") && !end.equals("hold")) {
            throw u.fail("end", "must be land, rtl or hold, was " + end);
        }
        MissionItem last = mission.lastNavigation().orElseThrow();
        if (mission.endsOnGround() || last.command() == MissionCommand.LOITER_UNLIMITED) {
            String own = last.command() == MissionCommand.LAND ? "land"
                    : last.command() == MissionCommand.RETURN_TO_LAUNCH ? "rtl" : "hold";
            if (u.has("end") && !end.equals(own)) {
                throw u.fail("end", "the mission file ends with " + last.command().describe()
                        + (own.equals("hold") ? ", where the copter holds for ever" : "")
                        + "; remove \"end\" or change the file's last item");
            }
            return mission;
        }
        if (!u.has("end")) {
            notes.add(u.path() + ": the mission ends in the air; the UAV lands at its last"
                    + " waypoint (\"end\": \"land\", the default; \"rtl\" or \"hold\" as"
                    + " ArduCopter holds in AUTO)");
        }
        return switch (end) {
            case "land" -> mission.withItem(MissionItem.of(MissionCommand.LAND,
                    MissionFrame.GLOBAL_RELATIVE_ALT, new GeoPoint(0, 0, 0)));
            case "rtl" -> mission.withItem(MissionItem.of(MissionCommand.RETURN_TO_LAUNCH,
                    MissionFrame.GLOBAL_RELATIVE_ALT, new GeoPoint(0, 0, 0)));
            default -> mission;
        };
    }

    /**
     * Returns the planned speed: "speed", else the mission's own (a {@code .plan}'s hoverSpeed),
     * else ArduCopter's default, said in one line.
     */
    private static double speed(JsonFields u, Mission mission, List<String> notes)
            throws ScenarioException {
        if (u.has("speed")) {
            double speed = u.number("speed", 0, 0, 15, " m/s");
            if (speed <= 0) {
                throw u.fail("speed", "must be within 0-15 m/s and above 0, was " + speed);
            }
            return speed;
        }
        if (mission.plannedSpeed().isPresent()) {
            double own = mission.plannedSpeed().get();
            if (own <= MAX_SPEED) {
                return own;
            }
            notes.add(u.path() + ": the mission's speed " + metres(own) + "/s is above the"
                    + " virtual copter's " + metres(MAX_SPEED) + "/s; it flies at "
                    + metres(MAX_SPEED) + "/s");
            return MAX_SPEED;
        }
        notes.add(u.path() + ": the mission states no speed; it flies at "
                + metres(DEFAULT_SPEED) + "/s, ArduCopter's WPNAV_SPEED default (3.5.7, the"
                + " paper's copters; 4.x's is 10 m/s); give \"speed\" for another");
        return DEFAULT_SPEED;
    }

    /** Says which DO_CHANGE_SPEED the virtual copter cannot fly as asked (1-15 m/s). */
    private static List<String> speedChanges(JsonFields u, Mission mission) {
        List<String> notes = new ArrayList<>();
        List<MissionItem> items = mission.items();
        for (int i = 0; i < items.size(); i++) {
            MissionItem item = items.get(i);
            boolean horizontal = item.param1() == 0 || item.param1() == 1;
            if (item.command() == MissionCommand.CHANGE_SPEED && horizontal
                    && (item.param2() > MAX_SPEED || (item.param2() > 0 && item.param2() < 1))) {
                double flown = Math.max(1, Math.min(MAX_SPEED, item.param2()));
                notes.add(u.path() + ": mission item " + (i + 1) + " (DO_CHANGE_SPEED "
                        + metres(item.param2()) + "/s) is flown at " + metres(flown)
                        + "/s, the virtual copter's range being 1-" + metres(MAX_SPEED) + "/s");
            }
        }
        return notes;
    }

    private static Mission inlineMission(JsonFields u, UtmProjection projection,
            GeoPoint origin, double altitude) throws ScenarioException {
        List<JsonNode> wps = u.array("waypoints");
        if (wps.size() < 2) {
            throw u.fail("waypoints", "need at least 2 points: the take-off and one waypoint");
        }
        UtmPoint o = projection.toUtm(origin);
        List<MissionItem> items = new ArrayList<>();
        for (int k = 0; k < wps.size(); k++) {
            JsonFields w = new JsonFields(u.fieldsFile(), u.child("waypoints[" + k + "]"),
                    wps.get(k));
            w.allowOnly("east", "north", "lat", "lon", "alt");
            double alt = w.number("alt", altitude, 1, 1000, " m");
            GeoPoint p;
            if (w.has("lat") || w.has("lon")) {
                if (w.has("east") || w.has("north")) {
                    throw w.fail("", "give east/north or lat/lon, not both");
                }
                p = new GeoPoint(w.requiredNumber("lat", -80, 84, " deg"),
                        w.requiredNumber("lon", -180, 180, " deg"), alt);
            } else {
                double east = w.requiredNumber("east", -1e6, 1e6, " m");
                double north = w.requiredNumber("north", -1e6, 1e6, " m");
                GeoPoint g = projection.toGeo(new UtmPoint(o.x() + east, o.y() + north, 0));
                p = new GeoPoint(g.latitudeDeg(), g.longitudeDeg(), alt);
            }
            MissionCommand cmd = k == 0 ? MissionCommand.TAKEOFF : MissionCommand.WAYPOINT;
            items.add(MissionItem.of(cmd, MissionFrame.GLOBAL_RELATIVE_ALT, p));
        }
        String end = u.text("end", "land");
        switch (end) {
            case "land" -> items.add(MissionItem.of(MissionCommand.LAND,
                    MissionFrame.GLOBAL_RELATIVE_ALT, new GeoPoint(0, 0, 0)));
            case "rtl" -> items.add(MissionItem.of(MissionCommand.RETURN_TO_LAUNCH,
                    MissionFrame.GLOBAL_RELATIVE_ALT, new GeoPoint(0, 0, 0)));
            case "hold" -> {
                // ArduCopter holds in AUTO at the last waypoint (mavlink-notes §2.6).
            }
            default -> throw u.fail("end", "must be land, rtl or hold, was " + end);
        }
        return new Mission(Optional.of(new GeoPoint(items.get(0).position().latitudeDeg(),
                items.get(0).position().longitudeDeg(), origin.altitude())), items,
                Optional.empty());
    }

    /** Formats metres without a needless ".0": "15 m", "8.9 m". */
    private static String metres(double value) {
        return (value == Math.rint(value) ? Long.toString((long) value)
                : String.format(Locale.ROOT, "%.6g", value).replaceAll("\\.?0+$", "")) + " m";
    }

    private static Path resolve(Path scenario, String mission) {
        Path p = Path.of(mission);
        if (p.isAbsolute()) {
            return p;
        }
        Path dir = scenario.toAbsolutePath().getParent();
        return dir == null ? p : dir.resolve(p).normalize();
    }
}
