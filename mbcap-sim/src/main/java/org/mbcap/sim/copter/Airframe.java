package org.mbcap.sim.copter;

import org.mbcap.geo.PlanarGeometry;

/**
 * The copter's body: true position and ground velocity, moved by the acceleration its
 * controllers command within what the airframe can do in the wind.
 *
 * <p>Air drag is k·|va|·va for the velocity va relative to the air (ground velocity minus
 * wind). The controllers work in ground velocity, as ArduCopter's do, and the attitude they
 * ask for includes what cancels the drag (its velocity loop's integrator learns it); the
 * horizontal thrust that takes is capped at g·tan(ANGLE_MAX). So the copter holds its ground
 * speed in a tailwind or crosswind as long as the needed air speed stays under √(g·tan θ / k),
 * and beyond that it is pushed back or drifts (reference §7.6 wind, paper Table 2).
 */
final class Airframe {

    /** The largest vertical acceleration the motors give or remove [m/s²]. */
    static final double MAX_VERTICAL_ACCEL = 5.0;

    double x;
    double y;
    double z;
    double vx;
    double vy;
    double vz;

    Airframe(double x, double y, double z) {
        this.x = x;
        this.y = y;
        this.z = z;
    }

    /**
     * Moves the body for {@code dt} s under commanded ground accelerations {@code (ax, ay, az)}
     * in wind {@code (wx, wy)}, with horizontal thrust limit {@code leanAccel} and drag
     * coefficient {@code drag}; returns the horizontal distance travelled [m].
     */
    double step(double ax, double ay, double az, double dt, double wx, double wy,
            double leanAccel, double drag) {
        double ux = vx - wx;
        double uy = vy - wy;
        double air = PlanarGeometry.hypot(ux, uy);
        double dragX = -drag * air * ux;
        double dragY = -drag * air * uy;
        double tx = ax - dragX;
        double ty = ay - dragY;
        double thrust = PlanarGeometry.hypot(tx, ty);
        if (thrust > leanAccel) {
            tx *= leanAccel / thrust;
            ty *= leanAccel / thrust;
        }
        double nvx = vx + (tx + dragX) * dt;
        double nvy = vy + (ty + dragY) * dt;
        double nvz = vz + Math.max(-MAX_VERTICAL_ACCEL, Math.min(MAX_VERTICAL_ACCEL, az)) * dt;
        // Trapezoidal position update: exact for a constant acceleration over the step.
        double dx = (vx + nvx) * 0.5 * dt;
        double dy = (vy + nvy) * 0.5 * dt;
        x += dx;
        y += dy;
        z += (vz + nvz) * 0.5 * dt;
        vx = nvx;
        vy = nvy;
        vz = nvz;
        return PlanarGeometry.hypot(dx, dy);
    }

    double groundSpeed() {
        return PlanarGeometry.hypot(vx, vy);
    }
}
