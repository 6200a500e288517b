package org.mbcap.sim.copter;

import java.util.List;
import org.mbcap.geo.PlanarGeometry;
import org.mbcap.geo.UtmPoint;

/**
 * Runs the mission in AUTO, item after item, and says when each is reached (mavlink-notes
 * §2.6: STATUSTEXT "Reached command #N" plus MISSION_ITEM_REACHED(N), then MISSION_CURRENT
 * N+1).
 *
 * <p>When a waypoint counts as reached is the guidance's: a "fast" one (3.5: any without a hold
 * time; 4.x: one followed by another waypoint or a loiter at a point) when the navigation target
 * gets there, which is before the copter does; any other once the copter is within
 * WPNAV_RADIUS, after which its hold time runs. A take-off is reached at its altitude, a LAND or
 * RTL at the confirmed touch-down.
 *
 * <p>The other items are flown as ArduCopter's ModeAuto flies them (ArduCopter/mode_auto.cpp):
 * a LOITER_TIME or LOITER_UNLIM flies to its point, always stopping there, and holds its time,
 * for ever for LOITER_UNLIM ({@code verify_loiter_unlimited}); a LOITER_TURNS flies to the
 * nearest point of its circle if more than 3 m away ({@code circle_movetoedge_start}) and then
 * circles ({@link CircleNavigator}, followed by the guidance) until its turns are done; a
 * NAV_DELAY changes no navigation target, so the copter holds where the last item left it; a
 * DO_CHANGE_SPEED changes the speed as the next navigation item starts (AP_Mission runs the DO
 * items between two navigation items when it advances to the second). Its speed is an override
 * of AUTO's, which ArduCopter clears whenever AUTO is entered ({@code ModeAuto::init},
 * desired_speed_override), so after a BRAKE or GUIDED and back the copter flies WPNAV_SPEED
 * until the next DO_CHANGE_SPEED; an RTL item flies WPNAV_SPEED too (ModeRTL re-initialises the
 * waypoint controller).
 */
final class MissionSequencer {

    /** Further than this from its circle, a LOITER_TURNS first flies to it [m] (AC_Circle). */
    private static final double CIRCLE_EDGE_DISTANCE = 3.0;
    /** CIRCLE_RADIUS default, the radius of a LOITER_TURNS whose radius is 0 [m]. */
    private static final double DEFAULT_CIRCLE_RADIUS = 10.0;

    private enum Stage {
        IDLE, TAKEOFF, FLY, HOLD, LAND_FLY, LAND_DESCEND, RTL, CIRCLE_EDGE, CIRCLE, COMPLETE
    }

    private final List<Leg> legs;
    private final ReturnHome rtl;
    private final double[] next = new double[3];
    private int index;
    private Stage stage = Stage.IDLE;
    private double holdLeft;
    private double circleZ;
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
        enter(ap);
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
        clearOverrides();
        if (stage == Stage.COMPLETE) {
            ap.guidance().setConfig(ap.config());
            ap.hold();
            return;
        }
        enter(ap);
    }

    /** Runs the mission logic after a physics step of {@code dt} s. */
    void step(Autopilot ap, double dt) {
        Guidance g = ap.guidance();
        switch (stage) {
            case TAKEOFF -> {
                if (!ap.spooling() && g.reached()) {
                    next(ap);
                }
            }
            case FLY -> {
                if (g.reached()) {
                    holdLeft = legs.get(index).holdSeconds();
                    if (holdLeft > 0) {
                        stage = Stage.HOLD;
                    } else {
                        next(ap);
                    }
                }
            }
            case HOLD -> {
                holdLeft -= dt;
                if (holdLeft <= 0) {
                    next(ap);
                }
            }
            case CIRCLE_EDGE -> {
                if (g.reached()) {
                    startCircle(ap);
                }
            }
            case CIRCLE -> {
                if (g.circleTurns() >= legs.get(index).count()) {
                    next(ap);
                }
            }
            case LAND_FLY -> {
                if (g.reached()) {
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

    /**
     * Returns the configuration AUTO flies with: {@code base} with the DO_CHANGE_SPEED
     * overrides, within the model's range; {@code base} itself during an RTL item or after the
     * mission.
     */
    CopterConfig withOverrides(CopterConfig base) {
        if ((speedOverride == 0 && climbOverride == 0 && descentOverride == 0)
                || stage == Stage.RTL || stage == Stage.COMPLETE) {
            return base;
        }
        CopterConfig.Builder b = base.toBuilder();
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

    private void next(Autopilot ap) {
        ap.reached(legs.get(index).seq());
        index++;
        enter(ap);
    }

    private void enter(Autopilot ap) {
        while (index < legs.size() && legs.get(index).kind() == LegKind.SPEED) {
            override(legs.get(index));
            index++;
        }
        if (index >= legs.size()) {
            stage = Stage.COMPLETE;
            ap.guidance().setConfig(ap.config());
            ap.missionComplete();
            if (ap.config().missionEnd() == MissionEnd.LAND) {
                ap.switchToLand();
            } else {
                ap.hold();
            }
            return;
        }
        Leg leg = legs.get(index);
        if (leg.kind() == LegKind.RETURN_TO_LAUNCH) {
            stage = Stage.RTL;
        }
        NavState s = ap.nav();
        Guidance g = ap.guidance();
        CopterConfig c = withOverrides(ap.config());
        boolean speedChange = c.wpSpeed() != g.config.wpSpeed()
                || c.climbSpeed() != g.config.climbSpeed()
                || c.descentSpeed() != g.config.descentSpeed();
        g.setConfig(c);
        switch (leg.kind()) {
            case TAKEOFF -> {
                stage = Stage.TAKEOFF;
                ap.climbTo(Math.max(leg.altitude(), s.z));
            }
            case WAYPOINT, SPLINE_WAYPOINT, LOITER -> {
                stage = Stage.FLY;
                UtmPoint w = leg.point().orElseThrow();
                // A loiter always stops at its point; a waypoint blends into a following
                // waypoint or loiter at a point (set_next_wp).
                Leg after = nextMove();
                boolean hasNext = leg.isWaypoint() && after != null && after.blendsIn();
                if (hasNext) {
                    UtmPoint n = after.point().orElseThrow();
                    next[0] = n.x();
                    next[1] = n.y();
                    next[2] = n.z();
                }
                g.waypoint(w.x(), w.y(), w.z(), leg.isWaypoint() && leg.holdSeconds() == 0,
                        hasNext ? next : null);
            }
            case CIRCLE -> enterCircle(ap, leg);
            case DELAY -> {
                stage = Stage.HOLD;
                holdLeft = leg.holdSeconds();
                // NAV_DELAY sets no target: the copter holds where the last item left it.
                g.keepTarget();
            }
            case LAND -> {
                boolean elsewhere = leg.point().map(p -> PlanarGeometry.hypot(p.x() - s.x,
                        p.y() - s.y) > ap.config().wpRadius()).orElse(false);
                if (elsewhere) {
                    UtmPoint at = leg.point().orElseThrow();
                    stage = Stage.LAND_FLY;
                    g.waypoint(at.x(), at.y(), g.targetZ(), false, null);
                } else {
                    stage = Stage.LAND_DESCEND;
                    ap.landHere();
                }
            }
            case RETURN_TO_LAUNCH -> rtl.start(ap);
            default -> throw new IllegalStateException("unknown leg kind " + leg.kind());
        }
        if (speedChange && (stage == Stage.FLY || stage == Stage.CIRCLE_EDGE
                || stage == Stage.LAND_FLY)) {
            // A DO_CHANGE_SPEED before this leg: 4.x's set_speed_xy replans the leg it hands
            // over to (update_track_with_speed_accel_limits), 3.5 takes the new limits.
            g.speedChanged();
        }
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
    private void enterCircle(Autopilot ap, Leg leg) {
        NavState s = ap.nav();
        UtmPoint centre = leg.point().orElseThrow();
        double[] edge = CircleNavigator.nearestPoint(centre.x(), centre.y(), radius(leg), s.x,
                s.y);
        double off = PlanarGeometry.hypot(edge[0] - s.x, edge[1] - s.y);
        circleZ = centre.z();
        if (off > CIRCLE_EDGE_DISTANCE || Math.abs(centre.z() - s.z) > 0.5) {
            stage = Stage.CIRCLE_EDGE;
            ap.guidance().waypoint(edge[0], edge[1], centre.z(), false, null);
        } else {
            startCircle(ap);
        }
    }

    private void startCircle(Autopilot ap) {
        Leg leg = legs.get(index);
        UtmPoint centre = leg.point().orElseThrow();
        stage = Stage.CIRCLE;
        ap.guidance().circle(centre.x(), centre.y(), radius(leg), leg.value() < 0, circleZ);
    }

    /** The circle's radius: |param3|, or CIRCLE_RADIUS for 0. */
    private static double radius(Leg leg) {
        return leg.value() == 0 ? DEFAULT_CIRCLE_RADIUS : Math.abs(leg.value());
    }

    /** Applies a DO_CHANGE_SPEED ({@code ModeAuto::do_change_speed}). */
    private void override(Leg speed) {
        switch ((int) speed.count()) {
            case 2 -> climbOverride = speed.value();
            case 3 -> descentOverride = speed.value();
            default -> speedOverride = speed.value();
        }
    }

    /** A speed commanded from outside the mission (DO_CHANGE_SPEED, PARAM_SET) wins over it. */
    void speedCommanded() {
        speedOverride = 0;
    }

    private void clearOverrides() {
        speedOverride = 0;
        climbOverride = 0;
        descentOverride = 0;
    }
}
