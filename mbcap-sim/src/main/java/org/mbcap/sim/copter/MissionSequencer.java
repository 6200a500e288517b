package org.mbcap.sim.copter;

import java.util.List;
import org.mbcap.geo.PlanarGeometry;
import org.mbcap.geo.UtmPoint;

/**
 * Runs the mission in AUTO, item after item, and says when each is reached (mavlink-notes
 * §2.6: STATUSTEXT "Reached command #N" plus MISSION_ITEM_REACHED(N), then MISSION_CURRENT
 * N+1).
 *
 * <p>A waypoint with no hold followed by another waypoint is "fast": the copter turns onto
 * the next leg without stopping, and the waypoint counts as reached when the turn starts,
 * which is why MISSION_ITEM_REACHED arrives before the corner is passed (reference §4 step
 * 8). Any other waypoint stops the copter: it is reached once the S-curve has ended, the
 * copter is within WPNAV_RADIUS and its hold time is over (mavlink-notes §2.7). A take-off is
 * reached at its altitude, a LAND or RTL at the confirmed touch-down.
 *
 * <p>The other items are flown as ArduCopter's ModeAuto flies them (ArduCopter/mode_auto.cpp):
 * a LOITER_TIME or LOITER_UNLIM flies to its point, always stopping there, and holds its time,
 * for ever for LOITER_UNLIM ({@code verify_loiter_unlimited}); a LOITER_TURNS flies to the
 * nearest point of its circle if more than 3 m away ({@code circle_movetoedge_start}) and then
 * circles ({@link CircleNavigator}) until its turns are done; a NAV_DELAY holds where the copter
 * is; a DO_CHANGE_SPEED changes the speed as the next navigation item starts (AP_Mission runs
 * the DO items between two navigation items when it advances to the second). Its speed is an
 * override of AUTO's, which ArduCopter clears whenever AUTO is entered ({@code ModeAuto::init},
 * desired_speed_override), so after a BRAKE or GUIDED and back the copter flies WPNAV_SPEED
 * until the next DO_CHANGE_SPEED.
 */
final class MissionSequencer {

    /** Turns sharper than this are flown as a stop, not a blend [rad]. */
    static final double MAX_BLEND_TURN = Math.toRadians(150);
    /** Lowest ramp acceleration a corner may use [m/s²]. */
    private static final double MIN_CORNER_ACCEL = 0.05;
    /** A blend needs at least this much room on each side of the corner [m]. */
    private static final double MIN_BLEND_ROOM = 0.5;
    /** Take-off counts as done within this of its altitude [m]. */
    private static final double TAKEOFF_TOLERANCE = 0.5;
    /** Further than this from its circle, a LOITER_TURNS first flies to it [m] (AC_Circle). */
    private static final double CIRCLE_EDGE_DISTANCE = 3.0;

    private enum Stage {
        IDLE, TAKEOFF, FLY, ARRIVE, HOLD, LAND_FLY, LAND_DESCEND, RTL, CIRCLE_EDGE, CIRCLE,
        COMPLETE
    }

    private final List<Leg> legs;
    private final ReturnHome rtl;
    private int index;
    private Stage stage = Stage.IDLE;
    private double holdLeft;
    private double accelIn;
    private double accelOut;
    private double targetZ;
    /** DO_CHANGE_SPEED overrides [m/s]: horizontal, climb, descent; 0 for none. */
    private double speedOverride;
    private double climbOverride;
    private double descentOverride;

    MissionSequencer(CopterMission mission, ReturnHome rtl) {
        this.legs = mission.legs();
        this.rtl = rtl;
    }

    /** Starts the mission from its first item, the take-off (the copter is on the ground). */
    void start(Autopilot ap) {
        index = 0;
        clearOverrides();
        ap.navFromTrueState();
        enter(ap, ap.config().wpAccel());
    }

    /**
     * Flies again toward the current item from wherever the copter is (mode AUTO after BRAKE,
     * GUIDED, ...): ArduCopter restarts the current command from the stopping point.
     */
    void resume(Autopilot ap) {
        if (stage == Stage.IDLE) {
            // AUTO entered in flight before the mission ever ran (a GUIDED take-off, then AUTO):
            // ArduCopter starts it from its first item; a take-off already below is done at once.
            start(ap);
            return;
        }
        if (stage == Stage.COMPLETE) {
            ap.stopAndHold();
            return;
        }
        clearOverrides();
        ap.navFromTrueState();
        enter(ap, ap.config().wpAccel());
    }

    /** Replans the leg in flight after a speed change (DO_CHANGE_SPEED acts at once). */
    void replan(Autopilot ap) {
        switch (stage) {
            case FLY, LAND_FLY, TAKEOFF, CIRCLE_EDGE -> {
                ap.navFromReference();
                enter(ap, ap.config().wpAccel());
            }
            case RTL -> rtl.replan(ap);
            default -> {
                // Stopped or landing: the next leg plans with the new speed.
            }
        }
    }

    /** Runs the mission logic after a physics step of {@code dt} s. */
    void step(Autopilot ap, double dt) {
        WaypointNavigator nav = ap.nav();
        switch (stage) {
            case TAKEOFF -> {
                if (nav.done() && Math.abs(ap.body().z - targetZ) < TAKEOFF_TOLERANCE) {
                    next(ap, ap.config().wpAccel());
                }
            }
            case FLY -> {
                if (nav.takeTurnStarted()) {
                    next(ap, accelOut);
                } else if (nav.done()) {
                    stage = Stage.ARRIVE;
                }
            }
            case ARRIVE -> {
                if (ap.within(nav.endX(), nav.endY(), nav.endZ())) {
                    holdLeft = legs.get(index).holdSeconds();
                    stage = Stage.HOLD;
                }
            }
            case HOLD -> {
                holdLeft -= dt;
                if (holdLeft <= 0) {
                    next(ap, ap.config().wpAccel());
                }
            }
            case CIRCLE_EDGE -> {
                if (nav.done() && ap.within(nav.endX(), nav.endY(), nav.endZ())) {
                    startCircle(ap);
                }
            }
            case CIRCLE -> {
                if (ap.circle().turns() >= legs.get(index).count()) {
                    ap.navFromTrueState();
                    next(ap, ap.config().wpAccel());
                }
            }
            case LAND_FLY -> {
                if (nav.done() && ap.within(nav.endX(), nav.endY(), nav.endZ())) {
                    stage = Stage.LAND_DESCEND;
                    ap.landHere();
                }
            }
            case RTL -> rtl.step(ap, dt);
            default -> {
                // IDLE, LAND_DESCEND (waits for touch-down), COMPLETE.
            }
        }
    }

    /** Tells the sequencer the landing of a LAND or RTL item is confirmed. */
    void landComplete(Autopilot ap) {
        if (stage == Stage.LAND_DESCEND || stage == Stage.RTL) {
            ap.reached(legs.get(index).seq());
            index = legs.size();
            stage = Stage.COMPLETE;
            ap.missionComplete();
        }
    }

    /** Returns the seq of the item being flown (MISSION_CURRENT), or the last one when done. */
    int currentSeq() {
        if (legs.isEmpty()) {
            return 0;
        }
        return legs.get(Math.min(index, legs.size() - 1)).seq();
    }

    private void next(Autopilot ap, double nextAccelIn) {
        ap.reached(legs.get(index).seq());
        index++;
        enter(ap, nextAccelIn);
    }

    private void enter(Autopilot ap, double nextAccelIn) {
        accelIn = nextAccelIn;
        while (index < legs.size() && legs.get(index).kind() == LegKind.SPEED) {
            override(legs.get(index));
            index++;
        }
        if (index >= legs.size()) {
            stage = Stage.COMPLETE;
            ap.missionComplete();
            if (ap.config().missionEnd() == MissionEnd.LAND) {
                ap.switchToLand();
            }
            return;
        }
        Leg leg = legs.get(index);
        WaypointNavigator nav = ap.nav();
        CopterConfig c = config(ap);
        switch (leg.kind()) {
            case TAKEOFF -> {
                stage = Stage.TAKEOFF;
                targetZ = Math.max(leg.altitude(), nav.endZ());
                nav.flyTo(nav.endX(), nav.endY(), targetZ, c.wpSpeed(), c.wpAccel(),
                        c.wpAccel(), false, c);
                ap.follow();
            }
            case WAYPOINT, SPLINE_WAYPOINT, LOITER -> {
                stage = Stage.FLY;
                flyWaypoint(ap, leg);
            }
            case CIRCLE -> enterCircle(ap, leg, c);
            case DELAY -> {
                stage = Stage.HOLD;
                holdLeft = leg.holdSeconds();
                ap.follow();  // holds where the reference ends: where the last item left it
            }
            case LAND -> {
                boolean elsewhere = leg.point().map(p -> PlanarGeometry.hypot(p.x() - nav.endX(),
                        p.y() - nav.endY()) > c.wpRadius()).orElse(false);
                if (elsewhere) {
                    UtmPoint at = leg.point().orElseThrow();
                    stage = Stage.LAND_FLY;
                    nav.flyTo(at.x(), at.y(), nav.endZ(), c.wpSpeed(), c.wpAccel(),
                            c.wpAccel(), false, c);
                    ap.follow();
                } else {
                    stage = Stage.LAND_DESCEND;
                    ap.landHere();
                }
            }
            case RETURN_TO_LAUNCH -> {
                stage = Stage.RTL;
                rtl.start(ap);
            }
            default -> throw new IllegalStateException("unknown leg kind " + leg.kind());
        }
    }

    /** Plans the leg to waypoint {@code leg}, blending into the next one when it is fast. */
    private void flyWaypoint(Autopilot ap, Leg leg) {
        WaypointNavigator nav = ap.nav();
        CopterConfig c = config(ap);
        UtmPoint w = leg.point().orElseThrow();
        UtmPoint from = new UtmPoint(nav.endX(), nav.endY(), nav.endZ());
        double speed = c.wpSpeed();
        double jerk = c.wpJerk();
        double maxCorner = 2 * c.wpAccel();  // WPNAV_ACCEL_C default: 2 x WPNAV_ACCEL
        accelOut = c.wpAccel();
        boolean blend = false;
        double len = from.distance2d(w);
        Leg after = nextMove();
        if (leg.isWaypoint() && leg.holdSeconds() == 0 && after != null && after.blendsIn()
                && len > MIN_BLEND_ROOM) {
            UtmPoint n = after.point().orElseThrow();
            double lenNext = w.distance2d(n);
            double turn = Math.abs(PlanarGeometry.signedTurn(from, w, n));
            if (lenNext > MIN_BLEND_ROOM && turn <= MAX_BLEND_TURN) {
                double room = Math.min(len - SCurve.rampDistance(speed, accelIn, jerk),
                        lenNext / 2);
                if (room >= MIN_BLEND_ROOM) {
                    blend = true;
                    double a = CornerPlanner.blendAccel(speed, turn, jerk, MIN_CORNER_ACCEL,
                            maxCorner);
                    if (SCurve.rampDistance(speed, a, jerk) > room) {
                        a = CornerPlanner.accelForDistance(speed, jerk, room, a, maxCorner);
                    }
                    accelOut = a;
                }
            }
        }
        nav.flyTo(w.x(), w.y(), w.z(), speed, accelIn, accelOut, blend, c);
        ap.follow();
    }

    /** Returns the next leg that moves the copter (speed changes skipped), or null. */
    private Leg nextMove() {
        for (int i = index + 1; i < legs.size(); i++) {
            if (legs.get(i).kind() != LegKind.SPEED) {
                return legs.get(i);
            }
        }
        return null;
    }

    /** Flies to the circle of a LOITER_TURNS, or starts circling if already on it. */
    private void enterCircle(Autopilot ap, Leg leg, CopterConfig c) {
        WaypointNavigator nav = ap.nav();
        UtmPoint centre = leg.point().orElseThrow();
        double radius = radius(leg);
        double[] edge = CircleNavigator.nearestPoint(centre.x(), centre.y(), radius, nav.endX(),
                nav.endY());
        double off = PlanarGeometry.hypot(edge[0] - nav.endX(), edge[1] - nav.endY());
        targetZ = centre.z();
        if (off > CIRCLE_EDGE_DISTANCE || Math.abs(centre.z() - nav.endZ()) > 0.5) {
            stage = Stage.CIRCLE_EDGE;
            nav.flyTo(edge[0], edge[1], centre.z(), c.wpSpeed(), accelIn, c.wpAccel(), false,
                    c);
            ap.follow();
        } else {
            startCircle(ap);
        }
    }

    private void startCircle(Autopilot ap) {
        Leg leg = legs.get(index);
        UtmPoint centre = leg.point().orElseThrow();
        stage = Stage.CIRCLE;
        ap.circle().start(centre.x(), centre.y(), radius(leg), leg.value() < 0, ap.body().x,
                ap.body().y, config(ap));
        ap.followCircle(targetZ);
    }

    /** The circle's radius: |param3|, or CIRCLE_RADIUS (10 m) for 0. */
    private static double radius(Leg leg) {
        return leg.value() == 0 ? 10.0 : Math.abs(leg.value());
    }

    /** Applies a DO_CHANGE_SPEED ({@code ModeAuto::do_change_speed}). */
    private void override(Leg speed) {
        switch ((int) speed.count()) {
            case 2 -> climbOverride = speed.value();
            case 3 -> descentOverride = speed.value();
            default -> speedOverride = speed.value();
        }
    }

    private void clearOverrides() {
        speedOverride = 0;
        climbOverride = 0;
        descentOverride = 0;
    }

    /** Returns the configuration with the DO_CHANGE_SPEED overrides, within the model's range. */
    private CopterConfig config(Autopilot ap) {
        CopterConfig c = ap.config();
        if (speedOverride == 0 && climbOverride == 0 && descentOverride == 0) {
            return c;
        }
        CopterConfig.Builder b = c.toBuilder();
        if (speedOverride > 0) {
            b.wpSpeed(Math.max(1, Math.min(15, speedOverride)));
        }
        if (climbOverride > 0) {
            b.climbSpeed(Math.max(0.1, Math.min(10, climbOverride)));
        }
        if (descentOverride > 0) {
            b.descentSpeed(Math.max(0.1, Math.min(10, descentOverride)));
        }
        return b.build();
    }
}
