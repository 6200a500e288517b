package org.mbcap.sim.copter;

import org.mbcap.geo.UtmPoint;

/**
 * Flies ArduCopter's return to launch, for mode RTL and for an RTL mission item: climb to
 * RTL_ALT above home if lower (stopping first), fly home at that altitude or the current one
 * if higher, hover RTL_LOIT_TIME above home, then land there (RTL_ALT_FINAL 0; mavlink-notes
 * §2.7).
 */
final class ReturnHome {

    private enum Stage { CLIMB, RETURN, LOITER, DESCEND }

    private final UtmPoint home;
    private Stage stage = Stage.DESCEND;
    private double returnZ;
    private double loiterLeft;

    ReturnHome(UtmPoint home) {
        this.home = home;
    }

    /** Starts the return from the copter's current state. */
    void start(Autopilot ap) {
        ap.navFromTrueState();
        WaypointNavigator nav = ap.nav();
        CopterConfig c = ap.config();
        returnZ = Math.max(nav.endZ(), home.z() + c.rtlAltitude());
        if (nav.endZ() < returnZ - 0.5) {
            stage = Stage.CLIMB;
            nav.flyTo(nav.endX(), nav.endY(), returnZ, c.wpSpeed(), c.wpAccel(), c.wpAccel(),
                    false, c);
        } else {
            flyHome(ap);
        }
        ap.follow();
    }

    /** Replans the flight home after a speed change. */
    void replan(Autopilot ap) {
        if (stage == Stage.RETURN) {
            ap.navFromReference();
            flyHome(ap);
        }
    }

    /** Advances the return after a physics step of {@code dt} s. */
    void step(Autopilot ap, double dt) {
        WaypointNavigator nav = ap.nav();
        switch (stage) {
            case CLIMB -> {
                if (nav.done()) {
                    flyHome(ap);
                }
            }
            case RETURN -> {
                if (nav.done() && ap.within(home.x(), home.y(), returnZ)) {
                    stage = Stage.LOITER;
                    loiterLeft = ap.config().rtlLoiterSeconds();
                }
            }
            case LOITER -> {
                loiterLeft -= dt;
                if (loiterLeft <= 0) {
                    stage = Stage.DESCEND;
                    ap.landHere();
                }
            }
            default -> {
                // DESCEND: the autopilot lands and reports the touch-down.
            }
        }
    }

    private void flyHome(Autopilot ap) {
        CopterConfig c = ap.config();
        stage = Stage.RETURN;
        ap.nav().flyTo(home.x(), home.y(), returnZ, c.wpSpeed(), c.wpAccel(), c.wpAccel(), false,
                c);
    }
}
