package org.mbcap.sim.copter;

import org.mbcap.geo.PlanarGeometry;

/**
 * The copter's body: true position and ground velocity, and the horizontal thrust its attitude
 * gives, moved by what the controllers command within what the airframe can do in the wind.
 *
 * <p>The controllers command an acceleration; it becomes a lean angle, capped at ANGLE_MAX
 * (g·tan θ), that the attitude reaches with the {@link AirframeModel}'s response. Air drag
 * ({@link AirframeModel#drag}) acts on the velocity relative to the air, so in a wind the
 * copter holds its ground speed only while the air speed it needs stays within its lean limit
 * (reference §7.6, paper Table 2). The thrust the copter flies with in cruise is what cancels
 * the drag: ArduCopter's velocity integrator learns it, and so does ours.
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
    /** Horizontal thrust acceleration the attitude gives now [m/s²]. */
    double tx;
    double ty;
    /** Its rate of change [m/s³]. */
    private double jx;
    private double jy;

    Airframe(double x, double y, double z) {
        this.x = x;
        this.y = y;
        this.z = z;
    }

    /**
     * Moves the body for {@code dt} s under commanded accelerations {@code (ax, ay, az)} in wind
     * {@code (wx, wy)}, with horizontal thrust limit {@code leanAccel}; returns the horizontal
     * distance travelled [m].
     */
    double step(double ax, double ay, double az, double dt, double wx, double wy,
            double leanAccel, AirframeModel model) {
        double n = PlanarGeometry.hypot(ax, ay);
        if (n > leanAccel) {
            ax *= leanAccel / n;
            ay *= leanAccel / n;
        }
        double k = model.attitudeGain();
        double alpha = model.attitudeAccel();
        jx = shapeRate(ax - tx, tx, jx, k, alpha, dt);
        jy = shapeRate(ay - ty, ty, jy, k, alpha, dt);
        tx += jx * dt;
        ty += jy * dt;
        double t = PlanarGeometry.hypot(tx, ty);
        if (t > leanAccel) {
            tx *= leanAccel / t;
            ty *= leanAccel / t;
        }
        double ux = vx - wx;
        double uy = vy - wy;
        double air = PlanarGeometry.hypot(ux, uy);
        double drag = air > 0 ? model.drag(air) / air : 0;
        double nvx = vx + (tx - drag * ux) * dt;
        double nvy = vy + (ty - drag * uy) * dt;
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

    /**
     * Returns the new rate of one thrust axis: the attitude's angle shaping (a square-root
     * controller of gain k, angular acceleration at most alpha) written on the thrust g·tan θ,
     * whose second derivative is g·(1 + tan²θ)·θ''.
     */
    private static double shapeRate(double error, double thrust, double rate, double k,
            double alpha, double dt) {
        double tan = thrust / CopterConfig.GRAVITY;
        double limit = CopterConfig.GRAVITY * (1 + tan * tan) * alpha;
        double wanted = SqrtController.output(error, k, limit, dt);
        double change = Math.max(-limit * dt, Math.min(limit * dt, wanted - rate));
        return rate + change;
    }

    /** Sets the body at rest, level, at {@code (x, y, z)}. */
    void placeAtRest(double px, double py, double pz) {
        x = px;
        y = py;
        z = pz;
        vx = 0;
        vy = 0;
        vz = 0;
        tx = 0;
        ty = 0;
        jx = 0;
        jy = 0;
    }

    /** Puts the body on the ground: no speed, no lean. */
    void touchDown(double ground) {
        z = ground;
        vx = 0;
        vy = 0;
        vz = 0;
        tx = 0;
        ty = 0;
        jx = 0;
        jy = 0;
    }

    double groundSpeed() {
        return PlanarGeometry.hypot(vx, vy);
    }
}
