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
    RETURN_TO_LAUNCH,
    /**
     * Flies to the leg's point and holds there for its hold time, for ever when infinite
     * (NAV_LOITER_TIME 19, NAV_LOITER_UNLIM 17): unlike a waypoint it always stops there.
     */
    LOITER,
    /**
     * Circles the leg's point for {@link Leg#count()} turns at radius |{@link Leg#value()}|,
     * counter-clockwise when negative (NAV_LOITER_TURNS 18, ArduCopter's AC_Circle).
     */
    CIRCLE,
    /** Holds where the copter is for the hold time (NAV_DELAY 93). */
    DELAY,
    /**
     * Changes the speed from here on (DO_CHANGE_SPEED 178): {@link Leg#value()} m/s of speed
     * type {@link Leg#count()} (0 air, 1 ground, 2 climb, 3 descent). Not reported as reached.
     */
    SPEED
}
