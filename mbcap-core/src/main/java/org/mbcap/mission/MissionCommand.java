package org.mbcap.mission;

import java.util.Optional;

/**
 * Lists the MAVLink mission commands ({@code MAV_CMD}) an mbcap mission may hold: what
 * QGroundControl and Mission Planner write for a multicopter and ArduCopter flies
 * ({@code ModeAuto::start_command}, ArduCopter/mode_auto.cpp).
 *
 * <p>Each command has a {@link Role}: navigation commands move the copter and are flown one
 * after the other; DO_CHANGE_SPEED changes the planned speed from there on; passive commands
 * (camera, gimbal, servo, ROI, conditions) move nothing, so the autopilot runs them and the
 * simulator and the protocol skip them. Any other command, such as DO_JUMP (177), which
 * repeats part of the mission, would change the path behind the protocol's back, so the readers
 * reject it instead of modelling it (reference §9.1).
 */
public enum MissionCommand {
    /**
     * MAV_CMD_NAV_WAYPOINT: fly to the position; param1 hold time [s], param2 acceptance radius
     * [m], param3 pass radius [m], param4 yaw [deg].
     */
    WAYPOINT(16, Role.NAVIGATION),
    /** MAV_CMD_NAV_LOITER_UNLIM: fly to the position and hold there for ever. */
    LOITER_UNLIMITED(17, Role.NAVIGATION),
    /**
     * MAV_CMD_NAV_LOITER_TURNS: circle the position param1 times at radius |param3| [m]
     * (negative: counter-clockwise; 0: ArduCopter's CIRCLE_RADIUS, 10 m).
     */
    LOITER_TURNS(18, Role.NAVIGATION),
    /** MAV_CMD_NAV_LOITER_TIME: fly to the position and hold there param1 seconds. */
    LOITER_TIME(19, Role.NAVIGATION),
    /** MAV_CMD_NAV_RETURN_TO_LAUNCH: fly home and land; no position. Only as the last item. */
    RETURN_TO_LAUNCH(20, Role.NAVIGATION),
    /** MAV_CMD_NAV_LAND: land, here or at the position if it has one. Only as the last item. */
    LAND(21, Role.NAVIGATION),
    /** MAV_CMD_NAV_TAKEOFF: climb to the altitude; only as the first navigation item. */
    TAKEOFF(22, Role.NAVIGATION),
    /** MAV_CMD_NAV_SPLINE_WAYPOINT: like {@link #WAYPOINT}, on a spline through the points. */
    SPLINE_WAYPOINT(82, Role.NAVIGATION),
    /** MAV_CMD_NAV_DELAY: hold where the copter is for param1 seconds (param1 &ge; 0). */
    DELAY(93, Role.NAVIGATION),
    /**
     * MAV_CMD_DO_CHANGE_SPEED: param1 speed type (0 air, 1 ground: the horizontal speed; 2
     * climb; 3 descent), param2 the speed [m/s]; ArduCopter ignores a speed &le; 0.
     */
    CHANGE_SPEED(178, Role.SPEED),
    /** MAV_CMD_NAV_ROI (deprecated): points the camera. */
    NAV_ROI(80, Role.PASSIVE),
    /** MAV_CMD_CONDITION_DELAY: delays the DO commands that follow, not the flight. */
    CONDITION_DELAY(112, Role.PASSIVE),
    /** MAV_CMD_CONDITION_DISTANCE: delays the DO commands that follow, not the flight. */
    CONDITION_DISTANCE(114, Role.PASSIVE),
    /** MAV_CMD_CONDITION_YAW: turns the copter's heading, not its path. */
    CONDITION_YAW(115, Role.PASSIVE),
    /** MAV_CMD_DO_SET_RELAY. */
    SET_RELAY(181, Role.PASSIVE),
    /** MAV_CMD_DO_REPEAT_RELAY. */
    REPEAT_RELAY(182, Role.PASSIVE),
    /** MAV_CMD_DO_SET_SERVO. */
    SET_SERVO(183, Role.PASSIVE),
    /** MAV_CMD_DO_REPEAT_SERVO. */
    REPEAT_SERVO(184, Role.PASSIVE),
    /** MAV_CMD_DO_LAND_START: marks where a landing sequence starts; moves nothing itself. */
    LAND_START(189, Role.PASSIVE),
    /** MAV_CMD_DO_SET_ROI_LOCATION: points camera and nose at a position. */
    SET_ROI_LOCATION(195, Role.PASSIVE),
    /** MAV_CMD_DO_SET_ROI_WPNEXT_OFFSET. */
    SET_ROI_WPNEXT_OFFSET(196, Role.PASSIVE),
    /** MAV_CMD_DO_SET_ROI_NONE. */
    SET_ROI_NONE(197, Role.PASSIVE),
    /** MAV_CMD_DO_CONTROL_VIDEO. */
    CONTROL_VIDEO(200, Role.PASSIVE),
    /** MAV_CMD_DO_SET_ROI: points camera and nose at a position. */
    SET_ROI(201, Role.PASSIVE),
    /** MAV_CMD_DO_DIGICAM_CONFIGURE. */
    DIGICAM_CONFIGURE(202, Role.PASSIVE),
    /** MAV_CMD_DO_DIGICAM_CONTROL. */
    DIGICAM_CONTROL(203, Role.PASSIVE),
    /** MAV_CMD_DO_MOUNT_CONFIGURE. */
    MOUNT_CONFIGURE(204, Role.PASSIVE),
    /** MAV_CMD_DO_MOUNT_CONTROL. */
    MOUNT_CONTROL(205, Role.PASSIVE),
    /** MAV_CMD_DO_SET_CAM_TRIGG_DIST: QGroundControl's survey camera trigger. */
    SET_CAM_TRIGG_DIST(206, Role.PASSIVE),
    /** MAV_CMD_DO_FENCE_ENABLE. */
    FENCE_ENABLE(207, Role.PASSIVE),
    /** MAV_CMD_DO_GRIPPER. */
    GRIPPER(211, Role.PASSIVE),
    /** MAV_CMD_DO_SET_CAM_TRIGG_INTERVAL. */
    SET_CAM_TRIGG_INTERVAL(214, Role.PASSIVE),
    /** MAV_CMD_SET_CAMERA_MODE (QGroundControl writes it before a survey). */
    SET_CAMERA_MODE(530, Role.PASSIVE),
    /** MAV_CMD_SET_CAMERA_ZOOM. */
    SET_CAMERA_ZOOM(531, Role.PASSIVE),
    /** MAV_CMD_SET_CAMERA_FOCUS. */
    SET_CAMERA_FOCUS(532, Role.PASSIVE),
    /** MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW. */
    GIMBAL_MANAGER_PITCHYAW(1000, Role.PASSIVE),
    /** MAV_CMD_DO_GIMBAL_MANAGER_CONFIGURE. */
    GIMBAL_MANAGER_CONFIGURE(1001, Role.PASSIVE),
    /** MAV_CMD_IMAGE_START_CAPTURE. */
    IMAGE_START_CAPTURE(2000, Role.PASSIVE),
    /** MAV_CMD_IMAGE_STOP_CAPTURE. */
    IMAGE_STOP_CAPTURE(2001, Role.PASSIVE),
    /** MAV_CMD_DO_TRIGGER_CONTROL. */
    TRIGGER_CONTROL(2003, Role.PASSIVE),
    /** MAV_CMD_VIDEO_START_CAPTURE. */
    VIDEO_START_CAPTURE(2500, Role.PASSIVE),
    /** MAV_CMD_VIDEO_STOP_CAPTURE. */
    VIDEO_STOP_CAPTURE(2501, Role.PASSIVE);

    /** What a command does to the flight. */
    public enum Role {
        /** Moves the copter: flown one after the other (AP_Mission's NAV commands). */
        NAVIGATION,
        /** Changes the planned speed from where it is run on. */
        SPEED,
        /** Moves nothing: the autopilot runs it, the simulator and the protocol skip it. */
        PASSIVE
    }

    private final int id;
    private final Role role;

    MissionCommand(int id, Role role) {
        this.id = id;
        this.role = role;
    }

    /** Returns the MAVLink command id. */
    public int id() {
        return id;
    }

    /** Returns what the command does to the flight. */
    public Role role() {
        return role;
    }

    /** Tells whether the command moves the copter (a NAV command). */
    public boolean isNavigation() {
        return role == Role.NAVIGATION;
    }

    /**
     * Tells whether the item's latitude, longitude and altitude mean something for this
     * command; for the others a file may leave them empty (QGroundControl writes null).
     */
    public boolean usesPosition() {
        return isNavigation() || this == SET_ROI_LOCATION || this == SET_ROI
                || this == LAND_START || this == NAV_ROI;
    }

    /**
     * Tells whether the command flies to a position of its own (lat/lon 0 meaning "where the
     * copter is", as {@code ModeAuto::loc_from_cmd} reads it): the waypoints and loiters.
     */
    public boolean fliesToPosition() {
        return this == WAYPOINT || this == SPLINE_WAYPOINT || this == LOITER_UNLIMITED
                || this == LOITER_TURNS || this == LOITER_TIME;
    }

    /** Returns "id (NAME)", as messages name a command. */
    public String describe() {
        return id + " (" + name() + ")";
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
