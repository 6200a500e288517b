package org.mbcap.sim.copter;

import java.util.function.IntConsumer;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.PlanarGeometry;

/**
 * The flight controller of the virtual copter: the current mode, the mission, the take-off
 * spool-up, the landing and disarming, and one physics step. What each mode makes the copter do
 * is the {@link Guidance} of its {@link VehicleProfile}'s generation; the autopilot and its
 * guidance fly on the {@link NavState} (the true state shifted by the GPS error the autopilot
 * cannot see), the {@link Airframe} moves the true body.
 */
final class Autopilot {

    /** Tolerance on altitude when checking a waypoint is reached [m]. */
    private static final double ALTITUDE_TOLERANCE = 1.0;

    private final VehicleProfile profile;
    private final Airframe body;
    private final NavState nav = new NavState();
    private final Guidance guidance;
    private MissionSequencer mission;
    private final ReturnHome rtl;
    private CopterMission plan;
    private final IntConsumer onReached;
    private final double ground;
    private final double[] accel = new double[3];
    private CopterConfig config;
    private double leanAccel;
    private double windX;
    private double windY;
    private double navErrorX;
    private double navErrorY;

    private FlightMode mode = FlightMode.STABILIZE;
    private boolean armed;
    private boolean landed = true;
    private boolean hasFlown;
    private boolean missionComplete;
    private boolean spooling;
    private double spoolLeft;
    private double climbZ;
    private double groundTime;
    private boolean touchedDown;
    private double pathLength;
    private int lastReachedSeq;

    Autopilot(VehicleProfile profile, CopterConfig config, CopterMission plan, Wind wind,
            IntConsumer onReached) {
        this.profile = profile;
        this.plan = plan;
        this.onReached = onReached;
        this.ground = plan.home().z();
        this.body = new Airframe(plan.home().x(), plan.home().y(), plan.home().z());
        this.rtl = new ReturnHome(plan.home());
        this.mission = new MissionSequencer(plan, rtl);
        this.config = config;
        this.leanAccel = config.leanAccel();
        setWind(wind);
        nav.update(body, 0, 0);
        this.guidance = Guidance.of(profile, nav, config, ground);
    }

    // ---- state ------------------------------------------------------------------------

    CopterConfig config() {
        return config;
    }

    void setConfig(CopterConfig c) {
        this.config = c;
        this.leanAccel = c.leanAccel();
        guidance.setConfig(guidanceConfig());
    }

    /**
     * Returns the configuration the guidance flies with: the autopilot's, with the mission's
     * DO_CHANGE_SPEED overrides in AUTO (ModeAuto's desired_speed_override).
     */
    private CopterConfig guidanceConfig() {
        return mode == FlightMode.AUTO ? mission.withOverrides(config) : config;
    }

    void setWind(Wind wind) {
        windX = wind.east();
        windY = wind.north();
    }

    /**
     * Sets the position error the autopilot flies with (its GPS bias): from now on it steers
     * its estimate, the true position plus this, to where it is told.
     */
    void setNavigationError(double ex, double ey) {
        navErrorX = ex;
        navErrorY = ey;
        nav.update(body, ex, ey);
    }

    Airframe body() {
        return body;
    }

    /** Returns what the autopilot believes about its motion. */
    NavState nav() {
        return nav;
    }

    Guidance guidance() {
        return guidance;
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
        missionComplete = false;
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
        climbTo(z);
    }

    /**
     * Climbs to {@code z}: on the ground the motors spool up first ({@link
     * AirframeModel#spoolUp}), in the air the climb starts at once.
     */
    void climbTo(double z) {
        if (landed) {
            landed = false;
            hasFlown = true;
            touchedDown = false;
            spooling = true;
            spoolLeft = profile.airframe().spoolUp();
            climbZ = z;
            return;
        }
        guidance.climb(z);
    }

    /** Tells whether the motors are still spooling up for a take-off. */
    boolean spooling() {
        return spooling;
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
            spooling = false;
            guidance.setConfig(config);
            guidance.brake();
        }
    }

    void loiter() {
        if (flying() && mode != FlightMode.LOITER) {
            mode = FlightMode.LOITER;
            spooling = false;
            guidance.setConfig(config);
            guidance.loiter();
        }
    }

    /** Flies to a GUIDED target; ignored while the motors spool up for a take-off. */
    void goTo(double x, double y, double z) {
        if (!flying() || spooling) {
            return;
        }
        mode = FlightMode.GUIDED;
        guidance.setConfig(config);
        guidance.goTo(x, y, z);
    }

    void land() {
        if (flying() && mode != FlightMode.LAND) {
            switchToLand();
        }
    }

    void returnToLaunch() {
        if (flying() && mode != FlightMode.RTL) {
            mode = FlightMode.RTL;
            guidance.setConfig(config);
            rtl.start(this);
        }
    }

    /**
     * Tells the guidance WPNAV_SPEED changed (DO_CHANGE_SPEED acts at once): the newest speed
     * wins over a mission's DO_CHANGE_SPEED override until the next one.
     */
    void speedChanged() {
        mission.speedCommanded();
        guidance.setConfig(guidanceConfig());
        if (flying()) {
            guidance.speedChanged();
        }
    }

    // ---- helpers for the mission and RTL logic ------------------------------------------

    void switchToLand() {
        mode = FlightMode.LAND;
        guidance.setConfig(config);
        landHere();
    }

    /** Lands where the copter stops (LAND; mavlink-notes §2.7 LAND_SPEED). */
    void landHere() {
        if (spooling) {
            spooling = false;
            landed = true;
            touchedDown = true;
            groundTime = 0;
            return;
        }
        guidance.land();
    }

    /** Holds where the copter stops (AUTO with nothing left to fly). */
    void hold() {
        if (!spooling) {
            guidance.hold();
        }
    }

    /** Tells whether the autopilot's estimate is within WPNAV_RADIUS of a point. */
    boolean within(double x, double y, double z) {
        return PlanarGeometry.hypot(x - nav.x, y - nav.y) <= config.wpRadius()
                && Math.abs(z - nav.z) <= Math.max(ALTITUDE_TOLERANCE, config.wpRadius());
    }

    void reached(int seq) {
        lastReachedSeq = seq;
        onReached.accept(seq);
    }

    void missionComplete() {
        missionComplete = true;
    }

    // ---- one physics step ----------------------------------------------------------------

    /** Runs the controllers and the physics for {@code dt} s. */
    void step(double dt) {
        if (spooling) {
            spoolLeft -= dt;
            if (spoolLeft <= 0) {
                spooling = false;
                nav.update(body, navErrorX, navErrorY);
                guidance.climb(climbZ);
            }
        } else if (!landed) {
            fly(dt);
        }
        nav.update(body, navErrorX, navErrorY);
        if (mode == FlightMode.AUTO) {
            mission.step(this, dt);
        } else if (mode == FlightMode.RTL) {
            rtl.step(this, dt);
        }
        if (armed && landed && !spooling) {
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
        nav.update(body, navErrorX, navErrorY);
        guidance.step(dt, accel);
        pathLength += body.step(accel[0], accel[1], accel[2], dt, windX, windY, leanAccel,
                profile.airframe());
        if (body.z <= ground) {
            touchGround();
        }
    }

    private void touchGround() {
        if (guidance.landing()) {
            body.touchDown(ground);
            landed = true;
            touchedDown = true;
            groundTime = 0;
        } else {
            body.z = ground;
            if (body.vz < 0) {
                body.vz = 0;
            }
        }
    }
}
