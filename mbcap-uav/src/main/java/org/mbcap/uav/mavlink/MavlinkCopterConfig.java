package org.mbcap.uav.mavlink;

import java.util.Objects;
import java.util.Optional;
import org.mbcap.geo.UtmProjection;

/**
 * How a {@link MavlinkCopter} talks to its flight controller.
 *
 * @param gcsSystemId the system id of our messages: 255, ArduPilot's default SYSID_MYGCS,
 *     so our heartbeats count for the GCS failsafe (mavlink-notes §2.8)
 * @param gcsComponentId the component id of our messages (190, as test clients use)
 * @param vehicleSystemId the flight controller's system id, or 0 to take the first autopilot
 *     whose heartbeat is heard
 * @param heartbeatTimeout the link counts as lost after this long without a heartbeat [s] (3),
 *     once it is steady (five heartbeats in a row, none more than 2 s after the one before)
 * @param bootHeartbeatTimeout the same before the link is steady [s] (5): a booting
 *     ArduCopter 3.5.7 falls silent for 3.2 s about 4.6 s after it starts
 *     (arducopter-measured.md §7), which is no link loss
 * @param reopenAfter a TCP link silent for this long is closed and opened again [s] (6)
 * @param positionRate the rate to ask GLOBAL_POSITION_INT at [Hz] (4, reference §1.7)
 * @param projection the run's UTM plane; empty to fix it from the flight controller's home
 */
public record MavlinkCopterConfig(int gcsSystemId, int gcsComponentId, int vehicleSystemId,
        double heartbeatTimeout, double bootHeartbeatTimeout, double reopenAfter,
        double positionRate, Optional<UtmProjection> projection) {

    /** The heartbeat timeout before the link is steady, when none is given [s]. */
    public static final double BOOT_HEARTBEAT_TIMEOUT = 5.0;

    /** ArduPilot's defaults and the reference's 4 Hz telemetry. */
    public static final MavlinkCopterConfig DEFAULTS = new MavlinkCopterConfig(255, 190, 0,
            3.0, BOOT_HEARTBEAT_TIMEOUT, 6.0, 4.0, Optional.empty());

    /** Checks the values. */
    public MavlinkCopterConfig {
        if (gcsSystemId < 1 || gcsSystemId > 255 || gcsComponentId < 0
                || gcsComponentId > 255 || vehicleSystemId < 0 || vehicleSystemId > 255) {
            throw new IllegalArgumentException("MAVLink ids must be 1..255 (component 0..255, "
                    + "vehicle 0 for any)");
        }
        if (!(heartbeatTimeout > 0) || !(bootHeartbeatTimeout >= heartbeatTimeout)
                || !(reopenAfter >= heartbeatTimeout)
                || !(positionRate > 0 && positionRate <= 50)) {
            throw new IllegalArgumentException("heartbeatTimeout must be > 0, "
                    + "bootHeartbeatTimeout and reopenAfter >= heartbeatTimeout and "
                    + "positionRate within (0, 50] Hz");
        }
        Objects.requireNonNull(projection, "projection");
    }

    /**
     * Returns this config with the given heartbeat timeout and reopen delay [s]; the timeout
     * before the link is steady stays 5 s, or the new timeout if that is longer.
     */
    public MavlinkCopterConfig withTimeouts(double newHeartbeatTimeout, double newReopenAfter) {
        return new MavlinkCopterConfig(gcsSystemId, gcsComponentId, vehicleSystemId,
                newHeartbeatTimeout, Math.max(BOOT_HEARTBEAT_TIMEOUT, newHeartbeatTimeout),
                newReopenAfter, positionRate, projection);
    }

    /** Returns this config with a fixed UTM plane. */
    public MavlinkCopterConfig withProjection(UtmProjection fixed) {
        return new MavlinkCopterConfig(gcsSystemId, gcsComponentId, vehicleSystemId,
                heartbeatTimeout, bootHeartbeatTimeout, reopenAfter, positionRate,
                Optional.of(fixed));
    }

    /** Returns this config sending as {@code systemId}/{@code componentId}. */
    public MavlinkCopterConfig withGcsId(int systemId, int componentId) {
        return new MavlinkCopterConfig(systemId, componentId, vehicleSystemId, heartbeatTimeout,
                bootHeartbeatTimeout, reopenAfter, positionRate, projection);
    }
}
