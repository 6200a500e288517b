package org.mbcap.sim.copter;

/** What a {@link Leg} of a {@link CopterMission} makes the copter do (mavlink-notes §2.6). */
public enum LegKind {
    /** Climbs vertically to the leg's altitude (MAV_CMD_NAV_TAKEOFF, 22). */
    TAKEOFF,
    /** Flies to the leg's point and holds there for its hold time (NAV_WAYPOINT, 16). */
    WAYPOINT,
    /** Flown as a {@link #WAYPOINT}: the model has no spline navigator (NAV_SPLINE_WAYPOINT). */
    SPLINE_WAYPOINT,
    /** Lands at the leg's point, or where it is when the leg has none (NAV_LAND, 21). */
    LAND,
    /** Returns home at RTL_ALT or higher and lands there (NAV_RETURN_TO_LAUNCH, 20). */
    RETURN_TO_LAUNCH
}
