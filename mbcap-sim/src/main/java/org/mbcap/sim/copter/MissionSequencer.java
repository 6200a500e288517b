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
 * time; 4.x: one followed by another waypoint) when the navigation target gets there, which is
 * before the copter does; any other once the copter is within WPNAV_RADIUS, after which its hold
 * time runs. A take-off is reached at its altitude, a LAND or RTL at the confirmed touch-down.
 */
final class MissionSequencer {

    private enum Stage { IDLE, TAKEOFF, FLY, HOLD, LAND_FLY, LAND_DESCEND, RTL, COMPLETE }

    private final List<Leg> legs;
    private final ReturnHome rtl;
    private final double[] next = new double[3];
    private int index;
    private Stage stage = Stage.IDLE;
    private double holdLeft;

    MissionSequencer(CopterMission mission, ReturnHome rtl) {
        this.legs = mission.legs();
        this.rtl = rtl;
    }

    /** Starts the mission from its first item, the take-off (the copter is on the ground). */
    void start(Autopilot ap) {
        index = 0;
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
        if (stage == Stage.COMPLETE) {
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

    private void next(Autopilot ap) {
        ap.reached(legs.get(index).seq());
        index++;
        enter(ap);
    }

    private void enter(Autopilot ap) {
        if (index >= legs.size()) {
            stage = Stage.COMPLETE;
            ap.missionComplete();
            if (ap.config().missionEnd() == MissionEnd.LAND) {
                ap.switchToLand();
            } else {
                ap.hold();
            }
            return;
        }
        Leg leg = legs.get(index);
        NavState s = ap.nav();
        Guidance g = ap.guidance();
        switch (leg.kind()) {
            case TAKEOFF -> {
                stage = Stage.TAKEOFF;
                ap.climbTo(Math.max(leg.altitude(), s.z));
            }
            case WAYPOINT, SPLINE_WAYPOINT -> {
                stage = Stage.FLY;
                UtmPoint w = leg.point().orElseThrow();
                boolean hasNext = index + 1 < legs.size() && legs.get(index + 1).isWaypoint();
                if (hasNext) {
                    UtmPoint n = legs.get(index + 1).point().orElseThrow();
                    next[0] = n.x();
                    next[1] = n.y();
                    next[2] = n.z();
                }
                g.waypoint(w.x(), w.y(), w.z(), leg.holdSeconds() == 0, hasNext ? next : null);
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
            case RETURN_TO_LAUNCH -> {
                stage = Stage.RTL;
                rtl.start(ap);
            }
            default -> throw new IllegalStateException("unknown leg kind " + leg.kind());
        }
    }
}
