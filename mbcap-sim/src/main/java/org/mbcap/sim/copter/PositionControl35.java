package org.mbcap.sim.copter;

import org.mbcap.geo.PlanarGeometry;

/**
 * ArduCopter 3.5's horizontal position controller (AC_PosControl 3.5 {@code
 * update_xy_controller}), written from its behaviour: the target is kept within a leash of the
 * copter; the position error becomes a velocity through the linear-then-square-root law; a PI
 * velocity loop (VEL_XY_P 1, VEL_XY_I 0.5, 5 Hz input filter) adds the feed-forward of the
 * velocity target's change; the acceleration is jerk-limited and low-passed at 2 Hz before it
 * becomes a lean angle.
 *
 * <p>Two modes, as in 3.5: {@link #updatePositionOnly} for waypoint navigation (the velocity
 * comes only from the position error, so the copter trails its target by the leash, which is
 * why 3.5 accelerates and turns as it does), and {@link #updateLimitedWithFeedForward} for
 * LOITER and BRAKE (the position correction is capped at 2 m/s and a desired velocity moves
 * the target).
 */
final class PositionControl35 {

    /** PSC_POSXY_P. */
    static final double POS_P = 1.0;
    private static final double VEL_P = 1.0;
    private static final double VEL_I = 0.5;
    private static final double VEL_IMAX = 10.0;
    private static final double VEL_FILTER_HZ = 5.0;
    private static final double ACCEL_FILTER_HZ = 2.0;
    /** POSCONTROL_ACCEL_XY_MAX: 980 cm/s². */
    private static final double ACCEL_MAX = 9.8;
    /** POSCONTROL_VEL_XY_MAX_FROM_POS_ERR: the most LOITER's position correction adds. */
    private static final double MAX_CORRECTION = 2.0;

    double targetX;
    double targetY;
    /** Desired (feed-forward) velocity of LOITER and BRAKE. */
    double desiredVx;
    double desiredVy;
    private double speed;
    private double accel;
    private double jerk;
    private double lastVx;
    private double lastVy;
    private double errorX;
    private double errorY;
    private double filteredX;
    private double filteredY;
    private double integralX;
    private double integralY;
    private double limitedX;
    private double limitedY;
    private double smoothX;
    private double smoothY;
    private boolean reset = true;
    private boolean freezeFeedForward;

    /** Returns the largest acceleration asked for at lean limit {@code leanAccel} [m/s²]. */
    static double maxAccel(double leanAccel) {
        return Math.min(leanAccel, ACCEL_MAX);
    }

    /** Sets the speed, acceleration and jerk limits the leash and the shaping use. */
    void setLimits(double speedLimit, double accelLimit, double jerkLimit) {
        speed = speedLimit;
        accel = accelLimit;
        jerk = jerkLimit;
    }

    double speed() {
        return speed;
    }

    double accel() {
        return accel;
    }

    /** Returns the leash for the current speed and acceleration [m]. */
    double leash() {
        return SqrtController.leash(speed, accel, POS_P);
    }

    /**
     * Engages the controller from the current attitude: the integrator takes the thrust the
     * copter flies with now, and the next step starts its filters afresh (3.5's {@code
     * init_xy_controller}).
     */
    void init(NavState s) {
        integralX = s.tx;
        integralY = s.ty;
        reset = true;
    }

    /** Suppresses the feed-forward for one step (a known jump of the target). */
    void freezeFeedForward() {
        freezeFeedForward = true;
    }

    /**
     * Writes into {@code out[0..1]} the point where the copter stops from its current velocity
     * (plus the velocity error while engaged) with the current acceleration, at most a leash
     * away (3.5's {@code get_stopping_point_xy}).
     */
    void stoppingPoint(NavState s, double[] out) {
        double vx = s.vx + errorX;
        double vy = s.vy + errorY;
        double v = PlanarGeometry.hypot(vx, vy);
        out[0] = s.x;
        out[1] = s.y;
        if (v < 1e-9) {
            return;
        }
        double d = v < accel / POS_P ? v / POS_P
                : accel / (2 * POS_P * POS_P) + v * v / (2 * accel);
        d = Math.min(d, leash());
        out[0] += d * vx / v;
        out[1] += d * vy / v;
    }

    /** Waypoint mode: velocity from the position error only, capped at the speed. */
    void updatePositionOnly(NavState s, double dt, double leanAccel, double[] out) {
        update(s, dt, leanAccel, false, out);
    }

    /** LOITER and BRAKE mode: the desired velocity moves the target and feeds forward. */
    void updateLimitedWithFeedForward(NavState s, double dt, double leanAccel, double[] out) {
        targetX += desiredVx * dt;
        targetY += desiredVy * dt;
        update(s, dt, leanAccel, true, out);
    }

    private void update(NavState s, double dt, double leanAccel, boolean feedForward,
            double[] out) {
        double ex = targetX - s.x;
        double ey = targetY - s.y;
        double d = PlanarGeometry.hypot(ex, ey);
        double leash = leash();
        if (d > leash) {
            targetX = s.x + leash * ex / d;
            targetY = s.y + leash * ey / d;
            ex = targetX - s.x;
            ey = targetY - s.y;
            d = leash;
        }
        double v = SqrtController.leashSpeed(d, POS_P, accel);
        double vtx = d > 0 ? v * ex / d : 0;
        double vty = d > 0 ? v * ey / d : 0;
        double n = PlanarGeometry.hypot(vtx, vty);
        if (feedForward) {
            if (n > MAX_CORRECTION) {
                vtx *= MAX_CORRECTION / n;
                vty *= MAX_CORRECTION / n;
            }
            vtx += desiredVx;
            vty += desiredVy;
        } else if (n > speed) {
            vtx *= speed / n;
            vty *= speed / n;
        }
        double ffx = 0;
        double ffy = 0;
        if (!reset && !freezeFeedForward) {
            ffx = (vtx - lastVx) / dt;
            ffy = (vty - lastVy) / dt;
        }
        freezeFeedForward = false;
        lastVx = vtx;
        lastVy = vty;
        errorX = vtx - s.vx;
        errorY = vty - s.vy;
        if (reset) {
            filteredX = errorX;
            filteredY = errorY;
        } else {
            double a = dt / (dt + 1 / (2 * Math.PI * VEL_FILTER_HZ));
            filteredX += (errorX - filteredX) * a;
            filteredY += (errorY - filteredY) * a;
        }
        integralX += VEL_I * filteredX * dt;
        integralY += VEL_I * filteredY * dt;
        double i = PlanarGeometry.hypot(integralX, integralY);
        if (i > VEL_IMAX) {
            integralX *= VEL_IMAX / i;
            integralY *= VEL_IMAX / i;
        }
        double ax = ffx + VEL_P * filteredX + integralX;
        double ay = ffy + VEL_P * filteredY + integralY;
        double most = maxAccel(leanAccel);
        double a = PlanarGeometry.hypot(ax, ay);
        if (a > most) {
            ax *= most / a;
            ay *= most / a;
        }
        if (reset) {
            limitedX = ax;
            limitedY = ay;
            smoothX = ax;
            smoothY = ay;
            reset = false;
        } else {
            double cx = ax - limitedX;
            double cy = ay - limitedY;
            double c = PlanarGeometry.hypot(cx, cy);
            double step = jerk * dt;
            if (c > step) {
                cx *= step / c;
                cy *= step / c;
            }
            limitedX += cx;
            limitedY += cy;
            double f = dt / (dt + 1 / (2 * Math.PI * ACCEL_FILTER_HZ));
            smoothX += (limitedX - smoothX) * f;
            smoothY += (limitedY - smoothY) * f;
        }
        out[0] = smoothX;
        out[1] = smoothY;
    }
}
