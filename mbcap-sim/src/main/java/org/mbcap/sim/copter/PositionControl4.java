package org.mbcap.sim.copter;

import org.mbcap.geo.PlanarGeometry;

/**
 * ArduCopter 4.x's horizontal position controller (AC_PosControl 4.x {@code
 * update_xy_controller}), written from its behaviour: the navigator hands it a desired
 * position, velocity and acceleration; the position error becomes a correction through the
 * square-root controller (PSC_POSXY_P 1) bounded by the correction speed and acceleration; a PID
 * velocity loop (PSC_VELXY_P 2, I 1, D 0.5, 5 Hz filters) adds to the acceleration feed-forward;
 * the total is capped at the lean limit, and the integrator does not grow along a capped
 * direction.
 */
final class PositionControl4 {

    private static final double POS_P = 1.0;
    private static final double VEL_P = 2.0;
    private static final double VEL_I = 1.0;
    private static final double VEL_D = 0.5;
    private static final double VEL_IMAX = 10.0;
    private static final double FILTER_HZ = 5.0;

    /** The desired state the navigator sets. */
    double px;
    double py;
    double vx;
    double vy;
    double ax;
    double ay;
    private double correctionSpeed;
    private double correctionAccel;
    private double integralX;
    private double integralY;
    private double errorX;
    private double errorY;
    private double lastX;
    private double lastY;
    private double derivX;
    private double derivY;
    private double limitX;
    private double limitY;
    private boolean first = true;

    /** Sets the speed and acceleration the position correction may use. */
    void setCorrection(double speed, double accel) {
        correctionSpeed = speed;
        correctionAccel = accel;
    }

    /**
     * Engages from the current motion: the desired state is where the copter is and how it
     * moves, the integrator takes the thrust it flies with ({@code init_xy_controller}).
     */
    void init(NavState s) {
        px = s.x;
        py = s.y;
        vx = s.vx;
        vy = s.vy;
        ax = 0;
        ay = 0;
        integralX = s.tx;
        integralY = s.ty;
        limitX = 0;
        limitY = 0;
        first = true;
    }

    /** Returns the position error x towards the desired position [m]. */
    double errorX(NavState s) {
        return px - s.x;
    }

    double errorY(NavState s) {
        return py - s.y;
    }

    /**
     * Writes into {@code out[0..1]} the point where the copter stops from its current velocity
     * with acceleration {@code accel} (4.x's {@code get_stopping_point_xy}).
     */
    static void stoppingPoint(NavState s, double accel, double[] out) {
        double v = s.groundSpeed();
        out[0] = s.x;
        out[1] = s.y;
        if (v < 1e-9) {
            return;
        }
        double d = v <= accel / POS_P ? v / POS_P
                : accel / (2 * POS_P * POS_P) + v * v / (2 * accel);
        out[0] += d * s.vx / v;
        out[1] += d * s.vy / v;
    }

    /** Runs the controller for {@code dt} s; writes the acceleration into {@code out[0..1]}. */
    void update(NavState s, double dt, double leanAccel, double[] out) {
        double ex = px - s.x;
        double ey = py - s.y;
        double e = PlanarGeometry.hypot(ex, ey);
        double c = Math.min(SqrtController.output(e, POS_P, correctionAccel, dt),
                correctionSpeed);
        double vtx = vx + (e > 0 ? c * ex / e : 0);
        double vty = vy + (e > 0 ? c * ey / e : 0);
        double rawX = vtx - s.vx;
        double rawY = vty - s.vy;
        if (first) {
            errorX = rawX;
            errorY = rawY;
            lastX = rawX;
            lastY = rawY;
            derivX = 0;
            derivY = 0;
            first = false;
        } else {
            double f = dt / (dt + 1 / (2 * Math.PI * FILTER_HZ));
            errorX += (rawX - errorX) * f;
            errorY += (rawY - errorY) * f;
            double dx = (errorX - lastX) / dt;
            double dy = (errorY - lastY) / dt;
            lastX = errorX;
            lastY = errorY;
            derivX += (dx - derivX) * f;
            derivY += (dy - derivY) * f;
        }
        double gx = VEL_I * errorX * dt;
        double gy = VEL_I * errorY * dt;
        if (limitX * gx + limitY * gy <= 0) {
            integralX += gx;
            integralY += gy;
        }
        double i = PlanarGeometry.hypot(integralX, integralY);
        if (i > VEL_IMAX) {
            integralX *= VEL_IMAX / i;
            integralY *= VEL_IMAX / i;
        }
        double tx = VEL_P * errorX + integralX + VEL_D * derivX + ax;
        double ty = VEL_P * errorY + integralY + VEL_D * derivY + ay;
        double t = PlanarGeometry.hypot(tx, ty);
        if (t > leanAccel) {
            limitX = tx;
            limitY = ty;
            tx *= leanAccel / t;
            ty *= leanAccel / t;
        } else {
            limitX = 0;
            limitY = 0;
        }
        out[0] = tx;
        out[1] = ty;
    }
}
