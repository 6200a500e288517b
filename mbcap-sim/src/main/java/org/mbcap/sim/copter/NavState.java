package org.mbcap.sim.copter;

/**
 * What the autopilot believes about its own motion: its position estimate (the true position
 * plus the GPS error it cannot see; reference §1.1) and velocity, and the horizontal thrust its
 * attitude gives. Every controller flies on this, never on the true position, as a real
 * autopilot flies on its EKF's output.
 */
final class NavState {

    double x;
    double y;
    double z;
    double vx;
    double vy;
    double vz;
    /** Horizontal thrust acceleration of the current attitude [m/s²]. */
    double tx;
    double ty;

    /** Copies the body's state, shifted by the navigation error {@code (ex, ey)}. */
    void update(Airframe body, double ex, double ey) {
        x = body.x + ex;
        y = body.y + ey;
        z = body.z;
        vx = body.vx;
        vy = body.vy;
        vz = body.vz;
        tx = body.tx;
        ty = body.ty;
    }

    double groundSpeed() {
        return Math.sqrt(vx * vx + vy * vy);
    }
}
