package org.mbcap.sim.copter;

import org.mbcap.geo.PlanarGeometry;

/**
 * 4.x's kinematic shaping of a desired state (control.cpp {@code shape_pos_vel_accel} and
 * {@code shape_vel_accel}), written from its behaviour: a GUIDED position target pulls the
 * desired velocity through a square-root law (gain ½·jerk/accel, half the acceleration), and a
 * desired velocity is reached with acceleration at most {@code accel} whose change is limited to
 * {@code jerk} (PSC_JERK_XY). BRAKE shapes the velocity to zero with 7.5 m/s²; GUIDED moves to
 * its target with WPNAV_ACCEL.
 */
final class Shaper4 {

    private Shaper4() {
    }

    /** Integrates the desired state of {@code p} over {@code dt} s with its acceleration. */
    static void integrate(PositionControl4 p, double dt) {
        p.px += p.vx * dt + p.ax * dt * dt / 2;
        p.py += p.vy * dt + p.ay * dt * dt / 2;
        p.vx += p.ax * dt;
        p.vy += p.ay * dt;
    }

    /** Shapes the desired state of {@code p} towards position {@code (tx, ty)}. */
    static void towards(PositionControl4 p, double tx, double ty, double speed, double accel,
            double jerk, double dt) {
        double ex = tx - p.px;
        double ey = ty - p.py;
        double e = PlanarGeometry.hypot(ex, ey);
        double v = Math.min(SqrtController.output(e, 0.5 * jerk / accel, 0.5 * accel, dt), speed);
        velocity(p, e > 0 ? v * ex / e : 0, e > 0 ? v * ey / e : 0, accel, jerk, dt);
    }

    /** Shapes the desired velocity of {@code p} towards {@code (wx, wy)}. */
    static void velocity(PositionControl4 p, double wx, double wy, double accel, double jerk,
            double dt) {
        double ex = wx - p.vx;
        double ey = wy - p.vy;
        double e = PlanarGeometry.hypot(ex, ey);
        double a = Math.min(SqrtController.output(e, jerk / accel, jerk, dt), accel);
        double dax = (e > 0 ? a * ex / e : 0) - p.ax;
        double day = (e > 0 ? a * ey / e : 0) - p.ay;
        double d = PlanarGeometry.hypot(dax, day);
        double most = jerk * dt;
        if (d > most) {
            dax *= most / d;
            day *= most / d;
        }
        p.ax += dax;
        p.ay += day;
    }
}
