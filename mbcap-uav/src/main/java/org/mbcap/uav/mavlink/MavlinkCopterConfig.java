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
 * @param heartbeatTimeout the link counts as lost after this long without a heartbeat [s] (3)
 * @param reopenAfter a TCP link silent for this long is closed and opened again [s] (6)
 * @param positionRate the rate to ask GLOBAL_POSITION_INT at [Hz] (4, reference §1.7)
 * @param projection the run's UTM plane; empty to fix it from the flight controller's home
 */
public record MavlinkCopterConfig(int gcsSystemId, int gcsComponentId, int vehicleSystemId,
        double heartbeatTimeout, double reopenAfter, double positionRate,
        Optional<UtmProjection> projection) {

    /** ArduPilot's defaults and the reference's 4 Hz telemetry. */
    public static final MavlinkCopterConfig DEFAULTS = new MavlinkCopterConfig(255, 190, 0,
            3.0, 6.0, 4.0, Optional.empty());

    /** Checks the values. */
    public MavlinkCopterConfig {
        if (gcsSystemId < 1 || gcsSystemId > 255 || gcsComponentId < 0
                || gcsComponentId > 255 || vehicleSystemId < 0 || vehicleSystemId > 255) {
            throw new IllegalArgumentException("MAVLink ids must be 1..255 (component 0..255, "
                    + "vehicle 0 for any)");
        }
        if (!(heartbeatTimeout > 0) || !(reopenAfter >= heartbeatTimeout)
                || !(positionRate > 0 && positionRate <= 50)) {
            throw new IllegalArgumentException("heartbeatTimeout must be > 0, reopenAfter >= "
                    + "heartbeatTimeout and positionRate within (0, 50] Hz");
        }
        Objects.requireNonNull(projection, "projection");
    }

    /** Returns this config with the given heartbeat timeout and reopen delay [s]. */
    public MavlinkCopterConfig withTimeouts(double newHeartbeatTimeout, double newReopenAfter) {
        return new MavlinkCopterConfig(gcsSystemId, gcsComponentId, vehicleSystemId,
                newHeartbeatTimeout, newReopenAfter, positionRate, projection);
    }

    /** Returns this config with a fixed UTM plane. */
    public MavlinkCopterConfig withProjection(UtmProjection fixed) {
        return new MavlinkCopterConfig(gcsSystemId, gcsComponentId, vehicleSystemId,
                heartbeatTimeout, reopenAfter, positionRate, Optional.of(fixed));
    }

    /** Returns this config sending as {@code systemId}/{@code componentId}. */
    public MavlinkCopterConfig withGcsId(int systemId, int componentId) {
        return new MavlinkCopterConfig(systemId, componentId, vehicleSystemId, heartbeatTimeout,
                reopenAfter, positionRate, projection);
    }
}
