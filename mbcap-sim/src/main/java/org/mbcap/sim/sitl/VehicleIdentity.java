package org.mbcap.sim.sitl;

import io.dronefleet.mavlink.common.AutopilotVersion;
import io.dronefleet.mavlink.common.MavProtocolCapability;
import io.dronefleet.mavlink.common.MavSeverity;
import io.dronefleet.mavlink.common.Statustext;
import io.dronefleet.mavlink.util.EnumValue;
import java.math.BigInteger;
import java.util.List;

/**
 * Who the virtual copter says it is: AUTOPILOT_VERSION (REQUEST_MESSAGE 148) and the banner
 * ArduPilot prints at boot, which ArduSim-style clients read to learn that the EKF uses GPS
 * (reference §7.2: two messages with "EKF", "IMU" and "using GPS").
 */
final class VehicleIdentity {

    /** The ArduCopter version it speaks for: 4.5.7, official (FIRMWARE_VERSION_TYPE 255). */
    static final long FLIGHT_SW_VERSION = (4L << 24) | (5L << 16) | (7L << 8) | 255L;

    private static final int CAPABILITIES = capabilities(
            MavProtocolCapability.MAV_PROTOCOL_CAPABILITY_MISSION_FLOAT,
            MavProtocolCapability.MAV_PROTOCOL_CAPABILITY_PARAM_FLOAT,
            MavProtocolCapability.MAV_PROTOCOL_CAPABILITY_MISSION_INT,
            MavProtocolCapability.MAV_PROTOCOL_CAPABILITY_COMMAND_INT,
            MavProtocolCapability.MAV_PROTOCOL_CAPABILITY_SET_POSITION_TARGET_LOCAL_NED,
            MavProtocolCapability.MAV_PROTOCOL_CAPABILITY_SET_POSITION_TARGET_GLOBAL_INT,
            MavProtocolCapability.MAV_PROTOCOL_CAPABILITY_MAVLINK2);

    private VehicleIdentity() {
    }

    /** Returns AUTOPILOT_VERSION for sysid {@code systemId} running {@code firmware}. */
    static AutopilotVersion autopilotVersion(int systemId, FirmwareProfile firmware) {
        return AutopilotVersion.builder().capabilities(EnumValue.create(CAPABILITIES))
                .flightSwVersion(firmware.flightSwVersion()).middlewareSwVersion(0)
                .osSwVersion(0)
                .boardVersion(0).vendorId(0).productId(0)
                .uid(BigInteger.valueOf(0x6D62_6361_7000L + systemId)).build();
    }

    /**
     * Returns the banner a link hears first: the firmware's version and frame and, once the
     * EKF uses GPS, the texts that say so, for an ArduSim-style client that connects later
     * (real ArduPilot says them once, when it happens; so does this copter while it boots).
     */
    static List<Statustext> banner(FirmwareProfile firmware, boolean usingGps) {
        List<Statustext> out = new java.util.ArrayList<>();
        for (String line : firmware.banner()) {
            out.add(StatusText.of(MavSeverity.MAV_SEVERITY_INFO, line));
        }
        if (usingGps) {
            out.add(StatusText.of(MavSeverity.MAV_SEVERITY_INFO, firmware.usingGpsText(0)));
            out.add(StatusText.of(MavSeverity.MAV_SEVERITY_INFO, firmware.usingGpsText(1)));
        }
        return out;
    }

    private static int capabilities(MavProtocolCapability... caps) {
        int bits = 0;
        for (MavProtocolCapability c : caps) {
            bits |= EnumValue.of(c).value();
        }
        return bits;
    }
}
