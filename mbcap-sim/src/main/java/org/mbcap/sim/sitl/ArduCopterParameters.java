package org.mbcap.sim.sitl;

import io.dronefleet.mavlink.common.MavParamType;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.mbcap.sim.copter.ArduParam;
import org.mbcap.sim.copter.CopterConfig;
import org.mbcap.sim.copter.VehicleProfile;
import org.mbcap.sim.copter.Wind;

/**
 * The parameter set of a virtual copter: the navigation parameters the model flies by (with
 * ArduCopter 4.x defaults, mavlink-notes §2.7), SITL's wind, the few others a ground station
 * or companion reads (sysids, frame, failsafe, AUTO_OPTIONS, the mission count), and the rest
 * of ArduCopter's common parameters, stored ({@code arducopter-stored.parm}), so that a ground
 * station sees the list it expects and a normal parameter file loads.
 */
final class ArduCopterParameters {

    private static final MavParamType REAL32 = MavParamType.MAV_PARAM_TYPE_REAL32;
    private static final MavParamType INT8 = MavParamType.MAV_PARAM_TYPE_INT8;
    private static final MavParamType INT16 = MavParamType.MAV_PARAM_TYPE_INT16;
    private static final MavParamType INT32 = MavParamType.MAV_PARAM_TYPE_INT32;

    private ArduCopterParameters() {
    }

    /** Returns the definitions for a copter with sysid {@code systemId}. */
    static List<ParameterTable.Definition> definitions(int systemId) {
        List<ParameterTable.Definition> d = new ArrayList<>();
        CopterConfig c = CopterConfig.ARDUCOPTER_DEFAULTS;
        for (ArduParam p : ArduParam.values()) {
            if (VehicleProfile.ARDUCOPTER_4.has(p)) {
                // The SITL-style copter answers as 4.x: 3.5's names are not its parameters.
                d.add(new ParameterTable.Definition(p.name(), p.read(c), typeOf(p), true,
                        false));
            }
        }
        d.add(new ParameterTable.Definition("SIM_WIND_SPD", Wind.CALM.speed(), REAL32, true,
                false));
        d.add(new ParameterTable.Definition("SIM_WIND_DIR", Wind.CALM.fromDeg(), REAL32, true,
                false));
        d.add(stored("SYSID_THISMAV", systemId, INT16));
        d.add(stored("SYSID_MYGCS", 255, INT16));
        d.add(stored("FS_GCS_ENABLE", 0, INT8));
        d.add(stored("FRAME_CLASS", 1, INT8));
        d.add(stored("FRAME_TYPE", 1, INT8));
        d.add(stored("ARMING_CHECK", 1, INT32));
        d.add(stored("AUTO_OPTIONS", 0, INT32));
        d.add(stored("GUID_TIMEOUT", 3, REAL32));
        d.add(stored("MIS_RESTART", 0, INT8));
        d.add(stored("PILOT_SPEED_UP", 250, INT16));
        d.add(stored("WP_YAW_BEHAVIOR", 2, INT8));
        d.add(stored("SERIAL0_PROTOCOL", 2, INT8));
        d.add(new ParameterTable.Definition("MIS_TOTAL", 1, INT16, false, true));
        // The stored list is ArduCopter's; the names the model flies by or reads are above.
        Set<String> defined = new HashSet<>();
        d.forEach(x -> defined.add(x.name()));
        STORED.forEach((name, value) -> {
            if (!defined.contains(name)) {
                d.add(stored(name, value, REAL32));
            }
        });
        return d;
    }

    /** The stored parameters of {@code arducopter-stored.parm}, read once. */
    private static final Map<String, Double> STORED = readStored();

    private static Map<String, Double> readStored() {
        Map<String, Double> m = new LinkedHashMap<>();
        try (InputStream in = ArduCopterParameters.class.getResourceAsStream(
                "arducopter-stored.parm")) {
            if (in == null) {
                throw new IllegalStateException("arducopter-stored.parm is missing");
            }
            String text = new String(in.readAllBytes(), StandardCharsets.US_ASCII);
            for (String line : text.split("\\R")) {
                String l = line.strip();
                if (l.isEmpty() || l.startsWith("#")) {
                    continue;
                }
                String[] f = l.split("[\\s,]+");
                m.put(f[0], Double.parseDouble(f[1]));
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return m;
    }

    private static ParameterTable.Definition stored(String name, double value,
            MavParamType type) {
        return new ParameterTable.Definition(name, value, type, false, false);
    }

    private static MavParamType typeOf(ArduParam p) {
        return switch (p) {
            case ANGLE_MAX, LAND_SPEED, LAND_ALT_LOW, DISARM_DELAY -> INT16;
            case RTL_ALT, RTL_LOIT_TIME -> INT32;
            default -> REAL32;
        };
    }
}
