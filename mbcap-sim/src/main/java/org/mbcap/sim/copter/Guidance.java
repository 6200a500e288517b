package org.mbcap.sim.copter;

/**
 * One ArduCopter generation's navigation: what each flight mode asks of the copter and the
 * controllers that fly it. The {@link Autopilot} switches modes and sequences the mission; a
 * guidance turns "fly to this waypoint", "brake", "loiter", "land here" into the acceleration
 * the airframe is commanded with, step by step, from the {@link NavState} (the autopilot's own
 * estimate). {@link Guidance35} flies like ArduCopter 3.5, {@link Guidance4} like 4.x.
 */
abstract class Guidance {

    final NavState state;
    CopterConfig config;
    /** The reference a LOITER_TURNS follows. */
    final CircleNavigator circle = new CircleNavigator();

    Guidance(NavState state, CopterConfig config) {
        this.state = state;
        this.config = config;
    }

    /** Returns the guidance of {@code profile}'s generation; {@code ground} is the ground's z. */
    static Guidance of(VehicleProfile profile, NavState state, CopterConfig config,
            double ground) {
        return switch (profile.generation()) {
            case ARDUCOPTER_3_5 -> new Guidance35(state, config, ground);
            case ARDUCOPTER_4 -> new Guidance4(state, config, ground);
        };
    }

    void setConfig(CopterConfig c) {
        config = c;
    }

    /**
     * Flies to a waypoint (AUTO, or RTL's legs). {@code noHold} says the item has no hold time;
     * {@code next} is the following waypoint, or null when the next item is not one: each
     * generation decides from these whether the waypoint is "fast" (flown through).
     */
    abstract void waypoint(double x, double y, double z, boolean noHold, double[] next);

    /** Tells whether the current waypoint counts as reached (MISSION_ITEM_REACHED). */
    abstract boolean reached();

    /** Flies to a GUIDED position target (MAV_CMD_NAV_WAYPOINT in GUIDED, SET_POSITION_TARGET). */
    abstract void goTo(double x, double y, double z);

    /**
     * Climbs vertically to altitude {@code z} above the point where the copter stops (a
     * take-off, RTL's climb).
     */
    abstract void climb(double z);

    /** BRAKE: stops as fast as this generation's BRAKE does, then holds. */
    abstract void brake();

    /** LOITER with the sticks centred: stops as LOITER does, then holds. */
    abstract void loiter();

    /** Holds where the copter stops from its current motion (AUTO at the end of a mission). */
    abstract void hold();

    /**
     * Keeps flying to where the current leg ends and holds there, or holds where the copter
     * stops when there is no leg (NAV_DELAY, which sets no navigation target).
     */
    abstract void keepTarget();

    /**
     * LOITER_TURNS: circles {@code (cx, cy)} at {@code radius}, counter-clockwise when {@code
     * counterClockwise}, from the point of the circle nearest the copter, holding altitude {@code
     * z} (ArduCopter's AC_Circle, as ModeAuto's circle_start sets it up).
     */
    void circle(double cx, double cy, double radius, boolean counterClockwise, double z) {
        circle.start(cx, cy, radius, counterClockwise, state.x, state.y, config);
        followCircle(z);
    }

    /** Returns the turns flown on the current circle ({@code AC_Circle::get_angle_total}). */
    double circleTurns() {
        return circle.turns();
    }

    /** Flies the {@link #circle} reference as this generation's AC_Circle does, at {@code z}. */
    abstract void followCircle(double z);

    /** LAND: stops and holds horizontally where LOITER would, and descends. */
    abstract void land();

    /** Tells the guidance WPNAV_SPEED changed in flight (DO_CHANGE_SPEED, PARAM_SET). */
    abstract void speedChanged();

    /**
     * Runs the controllers for {@code dt} s: writes the horizontal acceleration into {@code
     * out[0..1]} and the vertical one into {@code out[2]} [m/s²].
     */
    abstract void step(double dt, double[] out);

    /** Returns the altitude the guidance is holding or heading for now. */
    abstract double targetZ();

    /**
     * Returns the largest horizontal acceleration the controllers ask for at lean limit
     * {@code leanAccel} [m/s²]: 3.5 caps it at 9.8 m/s² (POSCONTROL_ACCEL_XY_MAX) too.
     */
    abstract double maxAccel(double leanAccel);

    /** Tells whether the copter is landing (LAND, or a landing item): touching ground ends it. */
    abstract boolean landing();
}
