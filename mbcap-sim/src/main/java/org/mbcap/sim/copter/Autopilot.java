package org.mbcap.sim.copter;

import java.util.function.IntConsumer;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.PlanarGeometry;

/**
 * The flight controller of the virtual copter: the current mode and what it asks of the
 * horizontal and vertical controllers, the controllers themselves, and one physics step.
 *
 * <p>Horizontally the copter either tracks the {@link WaypointNavigator}'s reference (AUTO,
 * GUIDED, RTL), stops with the {@link BrakeController} (BRAKE, LOITER, LAND), or holds a
 * point. The tracking law is ArduCopter's position and velocity loop with its default gains
 * (PSC_POSXY_P 1, PSC_VELXY_P 2; PSC_POSZ_P 1, PSC_VELZ_P 5) plus the reference's feed-forward,
 * so an unsaturated copter stays on the reference. When it cannot keep up (a headwind beyond
 * its lean limit) the reference slows down as ArduCopter's does ({@code
 * AC_WPNav::advance_wp_target_along_track}, track_scaler_dt).
 */
final class Autopilot {

    enum Horizontal { IDLE, NAV, STOP, HOLD, CIRCLE }

    enum Vertical { GROUND, NAV, HOLD, DESCEND }

    private static final double POS_XY_P = 1.0;
    private static final double VEL_XY_P = 2.0;
    private static final double POS_Z_P = 1.0;
    private static final double VEL_Z_P = 5.0;
    /** The most speed the position loops add to correct an error [m/s]. */
    private static final double MAX_CORRECTION_XY = 5.0;
    /** Tolerance on altitude when checking a waypoint is reached [m]. */
    private static final double ALTITUDE_TOLERANCE = 1.0;

    private final Airframe body;
    private final WaypointNavigator nav = new WaypointNavigator();
    private final CircleNavigator circle = new CircleNavigator();
    private MissionSequencer mission;
    private final ReturnHome rtl;
    private CopterMission plan;
    private final IntConsumer onReached;
    private final double ground;
    private CopterConfig config;
    private double leanAccel;
    private double windX;
    private double windY;

    private FlightMode mode = FlightMode.STABILIZE;
    private boolean armed;
    private boolean landed = true;
    private boolean hasFlown;
    private boolean missionComplete;
    private Horizontal horizontal = Horizontal.IDLE;
    private Vertical vertical = Vertical.GROUND;
    private double holdX;
    private double holdY;
    private double holdZ;
    private double scaler = 1;
    private double guidedX;
    private double guidedY;
    private double guidedZ;
    private double groundTime;
    private boolean touchedDown;
    private double pathLength;
    private int lastReachedSeq;

    Autopilot(CopterConfig config, CopterMission plan, Wind wind, IntConsumer onReached) {
        this.plan = plan;
        this.onReached = onReached;
        this.ground = plan.home().z();
        this.body = new Airframe(plan.home().x(), plan.home().y(), plan.home().z());
        this.rtl = new ReturnHome(plan.home());
        this.mission = new MissionSequencer(plan, rtl);
        setConfig(config);
        setWind(wind);
        holdX = body.x;
        holdY = body.y;
        holdZ = body.z;
    }

    // ---- state ------------------------------------------------------------------------

    CopterConfig config() {
        return config;
    }

    void setConfig(CopterConfig c) {
        this.config = c;
        this.leanAccel = c.leanAccel();
    }

    void setWind(Wind wind) {
        windX = wind.east();
        windY = wind.north();
    }

    Airframe body() {
        return body;
    }

    WaypointNavigator nav() {
        return nav;
    }

    CircleNavigator circle() {
        return circle;
    }

    FlightMode mode() {
        return mode;
    }

    boolean armed() {
        return armed;
    }

    boolean landed() {
        return landed;
    }

    boolean flying() {
        return armed && !landed;
    }

    boolean hasFlown() {
        return hasFlown;
    }

    boolean missionIsComplete() {
        return missionComplete;
    }

    double pathLength() {
        return pathLength;
    }

    int lastReachedSeq() {
        return lastReachedSeq;
    }

    int currentSeq() {
        return mission.currentSeq();
    }

    // ---- commands, at the moment they take effect ----------------------------------------

    void arm() {
        if (!armed) {
            armed = true;
            groundTime = 0;
        }
    }

    void disarm() {
        if (landed) {
            armed = false;
        }
    }

    /** Starts the mission on the ground (AUTO with a take-off first; mavlink-notes §2.4). */
    void startMission() {
        if (flying()) {
            resumeMission();
            return;
        }
        if (!armed || !plan.startsWithTakeoff()) {
            return;
        }
        mode = FlightMode.AUTO;
        landed = false;
        hasFlown = true;
        missionComplete = false;
        touchedDown = false;
        mission.start(this);
    }

    /** Switches to AUTO; already in AUTO it changes nothing, as ArduCopter's set_mode does. */
    void resumeMission() {
        if (!flying()) {
            startMission();
            return;
        }
        if (mode == FlightMode.AUTO) {
            return;
        }
        mode = FlightMode.AUTO;
        mission.resume(this);
    }

    /**
     * Takes off where the copter stands and climbs to {@code z}, keeping its mode: the user
     * take-off of GUIDED, LOITER, ALT_HOLD and POSHOLD (MAV_CMD_NAV_TAKEOFF; mavlink-notes §2.4).
     */
    void takeoff(double z) {
        if (!armed || !landed) {
            return;
        }
        landed = false;
        hasFlown = true;
        touchedDown = false;
        guidedX = body.x;
        guidedY = body.y;
        guidedZ = z;
        navFromTrueState();
        flyGuided();
    }

    /** Sets the mode on the ground, where it moves nothing until the copter takes off. */
    void setGroundMode(FlightMode m) {
        if (landed) {
            mode = m;
        }
    }

    /**
     * Replaces the mission (a MAVLink upload, or MISSION_SET_CURRENT); flying in AUTO, the
     * copter flies the new one from its first item on, from where it is.
     */
    void replaceMission(CopterMission next) {
        plan = next;
        mission = new MissionSequencer(next, rtl);
        missionComplete = false;
        if (flying() && mode == FlightMode.AUTO) {
            mission.start(this);
        }
    }

    void brake() {
        if (flying() && mode != FlightMode.BRAKE) {
            mode = FlightMode.BRAKE;
            stopAndHold();
        }
    }

    void loiter() {
        if (flying() && mode != FlightMode.LOITER) {
            mode = FlightMode.LOITER;
            stopAndHold();
        }
    }

    void goTo(double x, double y, double z) {
        if (!flying()) {
            return;
        }
        mode = FlightMode.GUIDED;
        guidedX = x;
        guidedY = y;
        guidedZ = z;
        navFromTrueState();
        flyGuided();
    }

    void land() {
        if (flying() && mode != FlightMode.LAND) {
            switchToLand();
        }
    }

    void returnToLaunch() {
        if (flying() && mode != FlightMode.RTL) {
            mode = FlightMode.RTL;
            rtl.start(this);
        }
    }

    /** Replans the leg in flight after WPNAV_SPEED changed (DO_CHANGE_SPEED). */
    void speedChanged() {
        if (!flying() || horizontal != Horizontal.NAV) {
            return;
        }
        switch (mode) {
            case AUTO -> mission.replan(this);
            case GUIDED -> {
                if (!nav.done()) {
                    navFromReference();
                    flyGuided();
                }
            }
            case RTL -> rtl.replan(this);
            default -> {
                // No other mode flies the navigator.
            }
        }
    }

    // ---- helpers for the mission and RTL logic ------------------------------------------

    void switchToLand() {
        mode = FlightMode.LAND;
        landHere();
    }

    /** Stops horizontally and holds the altitude the climb or descent stops at. */
    void stopAndHold() {
        horizontal = Horizontal.STOP;
        vertical = Vertical.HOLD;
        holdZ = body.z + body.vz * Math.abs(body.vz) / (2 * config.accelZ());
    }

    /** Stops horizontally and descends to touch-down (LAND; mavlink-notes §2.7 LAND_SPEED). */
    void landHere() {
        horizontal = Horizontal.STOP;
        vertical = Vertical.DESCEND;
    }

    /** Restarts the reference from the true position and velocity. */
    void navFromTrueState() {
        nav.reset(body.x, body.y, body.z, body.vx, body.vy, body.vz, config);
        scaler = 1;
    }

    /** Restarts the reference from where it is now, at the speed it moves now. */
    void navFromReference() {
        nav.reset(nav.px, nav.py, nav.pz, nav.vx * scaler, nav.vy * scaler, nav.vz * scaler,
                config);
        scaler = 1;
    }

    /** Makes both controllers track the navigator. */
    void follow() {
        horizontal = Horizontal.NAV;
        vertical = Vertical.NAV;
    }

    /**
     * Circles as {@code circle} was started, holding altitude {@code z} (a LOITER_TURNS once
     * the copter is on the circle).
     */
    void followCircle(double z) {
        horizontal = Horizontal.CIRCLE;
        vertical = Vertical.HOLD;
        holdZ = z;
    }

    /** Tells whether the copter is within WPNAV_RADIUS of a point (and near its altitude). */
    boolean within(double x, double y, double z) {
        return PlanarGeometry.hypot(x - body.x, y - body.y) <= config.wpRadius()
                && Math.abs(z - body.z) <= Math.max(ALTITUDE_TOLERANCE, config.wpRadius());
    }

    void reached(int seq) {
        lastReachedSeq = seq;
        onReached.accept(seq);
    }

    void missionComplete() {
        missionComplete = true;
    }

    private void flyGuided() {
        nav.flyTo(guidedX, guidedY, guidedZ, config.wpSpeed(), config.wpAccel(),
                config.wpAccel(), false, config);
        follow();
    }

    // ---- one physics step ----------------------------------------------------------------

    /** Runs the controllers and the physics for {@code dt} s. */
    void step(double dt) {
        if (!landed) {
            fly(dt);
        }
        if (mode == FlightMode.AUTO) {
            mission.step(this, dt);
        } else if (mode == FlightMode.RTL) {
            rtl.step(this, dt);
        }
        if (armed && landed) {
            groundTime += dt;
            if (touchedDown && groundTime >= config.landDetectorSeconds()) {
                touchedDown = false;
                if (mode == FlightMode.AUTO) {
                    mission.landComplete(this);
                }
                armed = false;
            } else if (!touchedDown && config.disarmDelay() > 0
                    && groundTime >= config.disarmDelay()) {
                // DISARM_DELAY 0 disables the auto-disarm, as in ArduCopter.
                armed = false;
            }
        }
    }

    private void fly(double dt) {
        double ax = 0;
        double ay = 0;
        if (horizontal == Horizontal.STOP) {
            double speed = body.groundSpeed();
            if (speed <= BrakeController.STOPPED_SPEED) {
                horizontal = Horizontal.HOLD;
                holdX = body.x;
                holdY = body.y;
            } else {
                double d = BrakeController.deceleration(speed, dt, config);
                ax = -body.vx / speed * d;
                ay = -body.vy / speed * d;
            }
        }
        if (horizontal == Horizontal.NAV) {
            updateScaler(dt);
            nav.advance(dt * scaler);
            double cx = POS_XY_P * (nav.px - body.x);
            double cy = POS_XY_P * (nav.py - body.y);
            double c = PlanarGeometry.hypot(cx, cy);
            if (c > MAX_CORRECTION_XY) {
                cx *= MAX_CORRECTION_XY / c;
                cy *= MAX_CORRECTION_XY / c;
            }
            double s2 = scaler * scaler;
            ax = nav.ax * s2 + VEL_XY_P * (nav.vx * scaler + cx - body.vx);
            ay = nav.ay * s2 + VEL_XY_P * (nav.vy * scaler + cy - body.vy);
        } else if (horizontal == Horizontal.CIRCLE) {
            circle.advance(dt);
            double cx = POS_XY_P * (circle.px - body.x);
            double cy = POS_XY_P * (circle.py - body.y);
            double c = PlanarGeometry.hypot(cx, cy);
            if (c > MAX_CORRECTION_XY) {
                cx *= MAX_CORRECTION_XY / c;
                cy *= MAX_CORRECTION_XY / c;
            }
            ax = circle.ax + VEL_XY_P * (circle.vx + cx - body.vx);
            ay = circle.ay + VEL_XY_P * (circle.vy + cy - body.vy);
        } else if (horizontal == Horizontal.HOLD) {
            double cx = POS_XY_P * (holdX - body.x);
            double cy = POS_XY_P * (holdY - body.y);
            double c = PlanarGeometry.hypot(cx, cy);
            if (c > MAX_CORRECTION_XY) {
                cx *= MAX_CORRECTION_XY / c;
                cy *= MAX_CORRECTION_XY / c;
            }
            ax = VEL_XY_P * (cx - body.vx);
            ay = VEL_XY_P * (cy - body.vy);
        }
        double az = verticalAccel();
        pathLength += body.step(ax, ay, az, dt, windX, windY, leanAccel,
                config.dragCoefficient());
        if (body.z <= ground) {
            touchGround();
        }
    }

    private double verticalAccel() {
        switch (vertical) {
            case NAV -> {
                double c = clamp(POS_Z_P * (nav.pz - body.z), config.descentSpeed(),
                        config.climbSpeed());
                return nav.az * scaler * scaler + VEL_Z_P * (nav.vz * scaler + c - body.vz);
            }
            case HOLD -> {
                double c = clamp(POS_Z_P * (holdZ - body.z), config.descentSpeed(),
                        config.climbSpeed());
                return VEL_Z_P * (c - body.vz);
            }
            case DESCEND -> {
                double target = body.z - ground > config.landAltLow() ? config.descentSpeed()
                        : config.landSpeed();
                double a = VEL_Z_P * (-target - body.vz);
                return Math.max(-config.accelZ(), Math.min(config.accelZ(), a));
            }
            default -> {
                return 0;
            }
        }
    }

    private static double clamp(double v, double down, double up) {
        return Math.max(-down, Math.min(up, v));
    }

    /**
     * Slows the reference when the copter falls behind it, as ArduCopter does: the scaler
     * aims at 0.05 + (v_along − P·e_along)/|v_ref| and follows with time constant
     * WPNAV_ACCEL/WPNAV_JERK.
     */
    private void updateScaler(double dt) {
        double vr = nav.speed();
        if (vr < 0.1) {
            return;
        }
        double dx = nav.vx / vr;
        double dy = nav.vy / vr;
        double dz = nav.vz / vr;
        double along = (nav.px - body.x) * dx + (nav.py - body.y) * dy + (nav.pz - body.z) * dz;
        double speed = body.vx * dx + body.vy * dy + body.vz * dz;
        double target = Math.max(0, Math.min(1, 0.05 + (speed - POS_XY_P * along) / vr));
        double tc = config.wpAccel() / config.wpJerk();
        scaler += (target - scaler) * Math.min(1, dt / tc);
    }

    private void touchGround() {
        body.z = ground;
        if (vertical == Vertical.DESCEND) {
            body.vx = 0;
            body.vy = 0;
            body.vz = 0;
            landed = true;
            touchedDown = true;
            groundTime = 0;
            horizontal = Horizontal.IDLE;
            vertical = Vertical.GROUND;
        } else if (body.vz < 0) {
            body.vz = 0;
        }
    }
}
