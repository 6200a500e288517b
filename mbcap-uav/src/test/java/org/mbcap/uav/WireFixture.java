package org.mbcap.uav;

import io.dronefleet.mavlink.common.MavMissionType;

/** A deliberate violation for {@code UavLayersTest}: the wiring speaking MAVLink itself. */
public final class WireFixture {

    /** Names a mission type. */
    public String name(MavMissionType type) {
        return type.name();
    }
}
