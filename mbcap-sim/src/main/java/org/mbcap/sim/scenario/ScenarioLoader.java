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
import org.mbcap.protocol.MbcapParamsJson;
import org.mbcap.sim.copter.GpsErrorModel;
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

    /** Where inline waypoints are measured from unless the scenario says: UPV, Valencia. */
    public static final GeoPoint DEFAULT_ORIGIN = new GeoPoint(39.482594, -0.346265, 0);

    private static final ObjectMapper JSON = JsonMapper.builder()
            .enable(JsonParser.Feature.STRICT_DUPLICATE_DETECTION).build();

    private ScenarioLoader() {
    }

    /** Reads the scenario in {@code file}. */
    public static Scenario load(Path file) throws ScenarioException {
        String text;
        try {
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
                "timeLimit", "physicsStep", "channel", "wind", "gpsError", "copter", "uavs",
                "randomFleet", "faults", "beaconAuth");
        String name = f.requiredText("name");
        if (!name.matches("[A-Za-z0-9._-]+")) {
            throw f.fail("name", "use letters, digits, '.', '_' and '-' only (it names files)");
        }
        String description = f.text("description", "");
        long seed = f.integer("seed", 1);
        Protocol protocol = Protocol.parse(f.text("protocol", "mbcap-e")).orElseThrow(() ->
                f.fail("protocol", "must be mbcap-e, mbcap-i or none"));
        ObjectNode overrides = paramOverrides(f);
        GeoPoint origin = origin(f);
        double altitude = f.number("altitude", 30, 1, 500, " m");
        double timeLimit = f.number("timeLimit", 3600, 1, 30 * 86_400, " s");
        double physicsStep = f.number("physicsStep", 0.05, 0.005, 0.1, " s");
        ChannelConfig channel = channel(f);
        Wind wind = wind(f);
        GpsErrorModel gps = gps(f);
        Map<String, Double> copter = copterParams(f);
        boolean listed = f.has("uavs");
        boolean random = f.has("randomFleet");
        if (listed == random) {
            throw f.fail("", "give either \"uavs\" (a list) or \"randomFleet\", not "
                    + (listed ? "both" : "neither"));
        }
        List<UavSpec> uavs = listed ? uavs(f, file, origin, altitude) : List.of();
        Optional<RandomFleetSpec> fleet = random ? Optional.of(randomFleet(f)) : Optional.empty();
        FaultSpec faults = FaultFields.faults(f);
        BeaconAuthSpec auth = FaultFields.beaconAuth(f);
        return new Scenario(file.toString(), name, description, seed, protocol, overrides,
                origin, timeLimit, physicsStep, channel, wind, gps, copter, uavs, fleet, faults,
                auth);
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

    private static GeoPoint origin(JsonFields f) throws ScenarioException {
        Optional<JsonFields> o = f.object("origin");
        if (o.isEmpty()) {
            return DEFAULT_ORIGIN;
        }
        JsonFields g = o.get();
        g.allowOnly("lat", "lon", "alt");
        return new GeoPoint(g.requiredNumber("lat", -80, 84, " deg"),
                g.requiredNumber("lon", -180, 180, " deg"), g.number("alt", 0, -500, 9000,
                        " m"));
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

    /** ArduPilot parameters for every copter, checked by setting them on a test copter. */
    private static Map<String, Double> copterParams(JsonFields f) throws ScenarioException {
        Optional<JsonFields> o = f.object("copter");
        if (o.isEmpty()) {
            return Map.of();
        }
        JsonFields g = o.get();
        List<String> known = new ArrayList<>(VirtualCopter.paramNames());
        known.removeIf(n -> n.startsWith("SIM_WIND"));  // the scenario's wind says that
        g.allowOnly(known.toArray(String[]::new));
        Map<String, Double> out = new TreeMap<>();
        VirtualCopter probe = CopterParams.probe();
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

    private static List<UavSpec> uavs(JsonFields f, Path file, GeoPoint origin, double altitude)
            throws ScenarioException {
        List<UavSpec> out = new ArrayList<>();
        Set<Long> ids = new HashSet<>();
        List<JsonNode> nodes = f.array("uavs");
        UtmProjection projection = UtmProjection.forHome(origin);
        for (int i = 0; i < nodes.size(); i++) {
            JsonFields u = new JsonFields(file, "uavs[" + i + "]", nodes.get(i));
            u.allowOnly("id", "speed", "mission", "waypoints", "startDelay", "end");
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
            Mission mission;
            String source;
            if (u.has("mission")) {
                Path missionFile = resolve(file, u.requiredText("mission"));
                try {
                    mission = MissionFiles.read(missionFile);
                } catch (MissionFormatException e) {
                    throw u.fail("mission", e.getMessage());
                }
                source = missionFile.toString();
            } else {
                mission = inlineMission(u, projection, origin, altitude);
                source = "inline";
            }
            double speed;
            if (u.has("speed")) {
                speed = u.number("speed", 0, 0, 15, " m/s");
                if (speed <= 0) {
                    throw u.fail("speed", "must be within 0-15 m/s and above 0, was " + speed);
                }
            } else if (mission.plannedSpeed().isPresent()
                    && mission.plannedSpeed().get() <= 15) {
                speed = mission.plannedSpeed().get();
            } else {
                throw u.fail("speed", "is required (the mission states no speed within 0-15 "
                        + "m/s)");
            }
            out.add(new UavSpec(id, speed, mission, source, u.number("startDelay", 0, 0, 86_400,
                    " s")));
        }
        return out;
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

    private static Path resolve(Path scenario, String mission) {
        Path p = Path.of(mission);
        if (p.isAbsolute()) {
            return p;
        }
        Path dir = scenario.toAbsolutePath().getParent();
        return dir == null ? p : dir.resolve(p).normalize();
    }
}
