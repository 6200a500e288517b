package org.mbcap.mission;

import java.util.Optional;

/**
 * Lists the MAVLink mission commands ({@code MAV_CMD}) that an mbcap mission may hold
 * (reference §9.1).
 *
 * <p>Any other command, such as DO_JUMP (177) or DO_CHANGE_SPEED (178), would change the path
 * or speed behind the protocol's back, so the readers reject it instead of modelling it.
 */
public enum MissionCommand {
    /**
     * MAV_CMD_NAV_WAYPOINT: fly to the position; param1 hold time [s], param2 acceptance radius
     * [m], param3 pass radius [m], param4 yaw [deg].
     */
    WAYPOINT(16),
    /** MAV_CMD_NAV_RETURN_TO_LAUNCH: fly home and land; no position. Only as the last item. */
    RETURN_TO_LAUNCH(20),
    /** MAV_CMD_NAV_LAND: land, here or at the position if it has one. Only as the last item. */
    LAND(21),
    /** MAV_CMD_NAV_TAKEOFF: climb to the altitude; only as the first item. */
    TAKEOFF(22),
    /** MAV_CMD_NAV_SPLINE_WAYPOINT: like {@link #WAYPOINT}, on a spline through the points. */
    SPLINE_WAYPOINT(82);

    private final int id;

    MissionCommand(int id) {
        this.id = id;
    }

    /** Returns the MAVLink command id. */
    public int id() {
        return id;
    }

    /** Finds the command with MAVLink id {@code id}, or empty if mbcap does not accept it. */
    public static Optional<MissionCommand> fromId(int id) {
        for (MissionCommand command : values()) {
            if (command.id == id) {
                return Optional.of(command);
            }
        }
        return Optional.empty();
    }
}
