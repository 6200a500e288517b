package org.mbcap.sim.copter;

import org.mbcap.geo.UtmPoint;

/**
 * Flies ArduCopter's return to launch, for mode RTL and for an RTL mission item: climb to
 * RTL_ALT above home if lower (from where the copter stops), fly home at that altitude or the
 * current one if higher, hover RTL_LOIT_TIME above home, then land there (RTL_ALT_FINAL 0;
 * mavlink-notes §2.7).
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
        NavState s = ap.nav();
        CopterConfig c = ap.config();
        double stopZ = VerticalControl.stoppingAltitude(s, c);
        returnZ = Math.max(stopZ, home.z() + c.rtlAltitude());
        if (stopZ < returnZ - 0.5) {
            stage = Stage.CLIMB;
            ap.guidance().climb(returnZ);
        } else {
            flyHome(ap);
        }
    }

    /** Advances the return after a physics step of {@code dt} s. */
    void step(Autopilot ap, double dt) {
        switch (stage) {
            case CLIMB -> {
                if (ap.guidance().reached()) {
                    flyHome(ap);
                }
            }
            case RETURN -> {
                if (ap.guidance().reached()) {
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
        stage = Stage.RETURN;
        ap.guidance().waypoint(home.x(), home.y(), returnZ, false, null);
    }
}
