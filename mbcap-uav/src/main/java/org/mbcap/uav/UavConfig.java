package org.mbcap.uav;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Iterator;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import org.mbcap.geo.UtmProjection;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.protocol.MbcapParamsJson;
import org.mbcap.uav.mavlink.MavlinkCopterConfig;

/**
 * The deployment's settings that are not on the command line, from {@code --config uav.json};
 * every field is optional:
 *
 * <pre>
 * {
 *   "protocol": {"riskDistance": 25},   parameter overrides of the --protocol preset
 *   "plannedSpeed": 5.0,                m/s, when the mission file has none
 *   "takeoffAltitude": 10.0,            m above home: asks for the GUIDED take-off a mission
 *                                       without a take-off item needs (else it is refused)
 *   "end": "land",                      land, rtl or hold when the mission ends in the air
 *   "rtlAltitude": 15.0,                m, ArduCopter RTL_ALT, for a final RTL item
 *   "startupTimeout": 120,              s of vehicle time to wait for the flight controller to
 *                                       be ready, and again for it to arm and take off once
 *                                       started; 0 = for ever (--startup-timeout)
 *   "maxHomeDistance": 1000,            m: refuse a mission whose first waypoint is farther
 *                                       from the flight controller's home (--force flies it)
 *   "heartbeatTimeout": 3.0,            s without a heartbeat before the link counts as lost
 *   "gcsSystemId": 255, "gcsComponentId": 190, "vehicleSystemId": 0,
 *   "positionRate": 4.0,                Hz of GLOBAL_POSITION_INT
 *   "utmZone": 30, "utmNorth": true     the fleet's shared UTM plane (default: from home)
 * }
 * </pre>
 *
 * @param protocolOverrides overrides of the protocol preset's parameters, or empty
 * @param plannedSpeed planned speed when the mission file states none [m/s]
 * @param takeoffAltitude take-off altitude when the mission has no take-off item [m], or empty:
 *     such a mission is then refused, as ArduCopter refuses AUTO on the ground
 * @param rtlAltitude ArduCopter's RTL_ALT [m]
 * @param startupTimeout longest wait for the flight controller to be ready, and again for it
 *     to arm and take off once started [s of vehicle time], 0 for ever
 * @param maxHomeDistance the largest distance from the flight controller's home to the
 *     mission's first waypoint [m]
 * @param copter how the MAVLink copter talks to the flight controller
 * @param end what the UAV does when the mission ends in the air
 */
public record UavConfig(Optional<JsonNode> protocolOverrides, double plannedSpeed,
        Optional<Double> takeoffAltitude, double rtlAltitude, double startupTimeout,
        double maxHomeDistance, MavlinkCopterConfig copter, FlightEnd end) {

    /**
     * The defaults: 5 m/s, RTL at 15 m, 120 s for the start-up (a real ArduCopter arms after
     * about 41 s, arducopter-measured.md §7), missions within 1 km of home, ArduPilot's MAVLink
     * defaults, land when the mission ends in the air.
     */
    public static final UavConfig DEFAULTS = new UavConfig(Optional.empty(), 5.0,
            Optional.empty(), 15.0, FlightSteps.STARTUP_TIMEOUT, PreflightCheck.MAX_HOME_DISTANCE,
            MavlinkCopterConfig.DEFAULTS, FlightEnd.LAND);

    private static final ObjectMapper JSON = new ObjectMapper();
    private static final Set<String> FIELDS = Set.of("protocol", "plannedSpeed",
            "takeoffAltitude", "rtlAltitude", "startupTimeout", "maxHomeDistance",
            "heartbeatTimeout",
            "gcsSystemId", "gcsComponentId", "vehicleSystemId", "positionRate", "utmZone",
            "utmNorth", "end");

    /** Checks the values. */
    public UavConfig {
        if (!(plannedSpeed > 0) || !(rtlAltitude > 0) || !(startupTimeout >= 0)
                || takeoffAltitude.map(a -> !(a > 0)).orElse(false)) {
            throw new IllegalArgumentException("plannedSpeed, rtlAltitude and takeoffAltitude "
                    + "must be > 0 and startupTimeout >= 0");
        }
        if (!(maxHomeDistance > 0)) {
            throw new IllegalArgumentException("maxHomeDistance must be > 0 m");
        }
        Objects.requireNonNull(end, "end");
    }

    /** Returns this config with {@code seconds} as the start-up timeout (0 for ever). */
    public UavConfig withStartupTimeout(double seconds) {
        return new UavConfig(protocolOverrides, plannedSpeed, takeoffAltitude, rtlAltitude,
                seconds, maxHomeDistance, copter, end);
    }

    /** Returns the preset {@code base} with this config's overrides applied. */
    public MbcapParams params(MbcapParams base) {
        return protocolOverrides.map(o -> MbcapParamsJson.withOverrides(base, o)).orElse(base);
    }

    /** The largest configuration file read [bytes]. */
    static final long MAX_FILE_BYTES = 1 << 20;

    /**
     * Reads {@code file}.
     *
     * @throws IllegalArgumentException with one line naming the file and the field
     */
    public static UavConfig load(Path file) {
        JsonNode tree;
        try {
            // A device or a huge file is refused before it is read (issue 23, item 10).
            if (Files.exists(file) && (!Files.isRegularFile(file)
                    || Files.size(file) > MAX_FILE_BYTES)) {
                throw new IllegalArgumentException(file + ": not a configuration file (a "
                        + "regular file of at most " + MAX_FILE_BYTES + " bytes)");
            }
            tree = JSON.readTree(Files.readString(file));
        } catch (NoSuchFileException e) {
            throw new IllegalArgumentException(file + ": no such file");
        } catch (JsonProcessingException e) {
            throw new IllegalArgumentException(file + ":" + e.getLocation().getLineNr()
                    + ": not valid JSON: " + e.getOriginalMessage());
        } catch (IOException e) {
            throw new IllegalArgumentException(file + ": cannot read: " + e.getMessage());
        }
        try {
            return fromTree(tree);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(file + ": " + e.getMessage(), e);
        }
    }

    /** Reads a parsed document; errors name the field. */
    public static UavConfig fromTree(JsonNode tree) {
        if (tree == null || !tree.isObject()) {
            throw new IllegalArgumentException("the configuration must be a JSON object");
        }
        for (Iterator<String> it = tree.fieldNames(); it.hasNext();) {
            String name = it.next();
            if (!FIELDS.contains(name)) {
                throw new IllegalArgumentException("unknown field '" + name + "'; known: "
                        + String.join(", ", new java.util.TreeSet<>(FIELDS)));
            }
        }
        UavConfig d = DEFAULTS;
        MavlinkCopterConfig c = d.copter();
        Optional<JsonNode> overrides = Optional.ofNullable(tree.get("protocol"));
        overrides.ifPresent(o -> MbcapParamsJson.withOverrides(MbcapParams.MBCAP_E, o));
        MavlinkCopterConfig copter = new MavlinkCopterConfig(
                integer(tree, "gcsSystemId", c.gcsSystemId()),
                integer(tree, "gcsComponentId", c.gcsComponentId()),
                integer(tree, "vehicleSystemId", c.vehicleSystemId()),
                number(tree, "heartbeatTimeout", c.heartbeatTimeout()),
                Math.max(c.bootHeartbeatTimeout(), number(tree, "heartbeatTimeout",
                        c.heartbeatTimeout())),
                Math.max(2 * number(tree, "heartbeatTimeout", c.heartbeatTimeout()),
                        c.reopenAfter()),
                number(tree, "positionRate", c.positionRate()),
                tree.has("utmZone") ? Optional.of(UtmProjection.of(
                        integer(tree, "utmZone", 0), bool(tree, "utmNorth", true)))
                        : Optional.empty());
        Optional<Double> takeoff = tree.has("takeoffAltitude")
                ? Optional.of(number(tree, "takeoffAltitude", 0)) : Optional.empty();
        FlightEnd end = d.end();
        if (tree.has("end")) {
            JsonNode e = tree.get("end");
            end = FlightEnd.parse(e.isTextual() ? e.asText() : "").orElseThrow(() ->
                    new IllegalArgumentException("'end' must be \"land\", \"rtl\" or"
                            + " \"hold\""));
        }
        return new UavConfig(overrides, number(tree, "plannedSpeed", d.plannedSpeed()),
                takeoff, number(tree, "rtlAltitude", d.rtlAltitude()),
                number(tree, "startupTimeout", d.startupTimeout()),
                number(tree, "maxHomeDistance", d.maxHomeDistance()), copter, end);
    }

    private static double number(JsonNode tree, String name, double fallback) {
        JsonNode v = tree.get(name);
        if (v == null) {
            return fallback;
        }
        if (!v.isNumber()) {
            throw new IllegalArgumentException("'" + name + "' must be a number");
        }
        return v.asDouble();
    }

    private static int integer(JsonNode tree, String name, int fallback) {
        JsonNode v = tree.get(name);
        if (v == null) {
            return fallback;
        }
        if (!v.isIntegralNumber()) {
            throw new IllegalArgumentException("'" + name + "' must be a whole number");
        }
        return v.asInt();
    }

    private static boolean bool(JsonNode tree, String name, boolean fallback) {
        JsonNode v = tree.get(name);
        if (v == null) {
            return fallback;
        }
        if (!v.isBoolean()) {
            throw new IllegalArgumentException("'" + name + "' must be true or false");
        }
        return v.asBoolean();
    }
}
