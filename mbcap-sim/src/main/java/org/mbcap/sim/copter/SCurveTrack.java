package org.mbcap.sim.copter;

/**
 * ArduCopter 4.x's waypoint navigation (AC_WPNav 4.x with SCurve), written from its
 * behaviour: the target moves along the leg's S-curve; a "fast" waypoint starts the next leg's
 * S-curve while this one ramps down, superposed, but only once both are far enough into their
 * ramps that the turn's mid-point passes within WPNAV_RADIUS of the waypoint, slower than either
 * leg and with less than WPNAV_ACCEL_C of acceleration; before that the copter slows along the
 * leg. So 4.x passes every corner within about a metre or two and slows to a speed that depends
 * on the angle, never cutting by the tens of metres 3.5 does.
 *
 * <p>When the copter falls behind its target (a headwind, the lean limit) the S-curve's clock
 * slows as 4.x's does ({@code advance_wp_target_along_track}: the time scaler aims at 0.05 +
 * (v_along − P·e_along)/|v_target| with time constant WPNAV_ACCEL/WPNAV_JERK).
 */
final class SCurveTrack {

    private final double[] a = new double[3];
    private final double[] b = new double[3];
    private SCurveLeg leg;
    private SCurveLeg next;
    private boolean fast;
    private boolean finished;
    private boolean nextStarted;
    private double scaler = 1;

    double px;
    double py;
    double pz;
    double vx;
    double vy;
    double vz;
    double ax;
    double ay;
    double az;

    /** Tells whether a leg is being flown. */
    boolean active() {
        return leg != null;
    }

    void clear() {
        leg = null;
        next = null;
        scaler = 1;
    }

    /**
     * Starts a leg from {@code (fx, fy, fz)} to {@code (tx, ty, tz)}; {@code nextPoint} (or
     * null) is where the mission goes after, and the waypoint is fast when it has no hold time
     * and a next waypoint (4.x's set_wp_destination_next).
     */
    void start(double fx, double fy, double fz, double tx, double ty, double tz, boolean noHold,
            double[] nextPoint, CopterConfig c, double tj) {
        leg = SCurveLeg.between(fx, fy, fz, tx, ty, tz, 0, c, tj);
        planNext(noHold, nextPoint, c, tj);
        finished = false;
        scaler = 1;
        evaluate();
    }

    /**
     * Makes the leg already started towards {@code (tx, ty, tz)} the current one, if there is
     * such a leg under way (a fast waypoint's hand-over), and plans the one after; returns false
     * when there is none.
     */
    boolean handOver(double tx, double ty, double tz, boolean noHold, double[] nextPoint,
            CopterConfig c, double tj) {
        if (next == null || !nextStarted || Math.abs(next.targetX() - tx) > 1e-6
                || Math.abs(next.targetY() - ty) > 1e-6 || Math.abs(next.targetZ() - tz) > 1e-6) {
            return false;
        }
        leg = next;
        planNext(noHold, nextPoint, c, tj);
        finished = false;
        return true;
    }

    private void planNext(boolean noHold, double[] nextPoint, CopterConfig c, double tj) {
        nextStarted = false;
        if (nextPoint == null) {
            next = null;
            fast = false;
            return;
        }
        next = SCurveLeg.between(leg.targetX(), leg.targetY(), leg.targetZ(), nextPoint[0],
                nextPoint[1], nextPoint[2], 0, c, tj);
        fast = noHold;
    }

    /**
     * Replans the current leg at the new WPNAV_SPEED from where its target is, at the speed it
     * moves (a speed change in flight); a turn already under way finishes first.
     */
    void replan(CopterConfig c, double tj) {
        if (leg == null || finished || nextStarted) {
            return;
        }
        double speed = Math.sqrt(vx * vx + vy * vy + vz * vz);
        leg = SCurveLeg.between(px, py, pz, leg.targetX(), leg.targetY(), leg.targetZ(), speed,
                c, tj);
        if (next != null) {
            next = SCurveLeg.between(leg.targetX(), leg.targetY(), leg.targetZ(),
                    next.targetX(), next.targetY(), next.targetZ(), 0, c, tj);
        }
        scaler = 1;
        evaluate();
    }

    /** Tells whether the leg counts as done: its end, or half-way through a fast turn. */
    boolean finished() {
        return finished;
    }

    /** Tells whether the current waypoint is fast. */
    boolean fast() {
        return fast;
    }

    double destinationX() {
        return leg.targetX();
    }

    double destinationY() {
        return leg.targetY();
    }

    double destinationZ() {
        return leg.targetZ();
    }

    /**
     * Advances the target for a step of {@code dt} s, given the copter's position error
     * {@code (ex, ey, ez)} towards the target and its velocity.
     */
    void advance(double dt, double ex, double ey, double ez, NavState s, CopterConfig c) {
        if (leg == null) {
            return;
        }
        double speed = Math.sqrt(vx * vx + vy * vy + vz * vz);
        double wanted = 1;
        if (speed > 1e-6) {
            double dx = vx / speed;
            double dy = vy / speed;
            double dz = vz / speed;
            double along = ex * dx + ey * dy + ez * dz;
            double v = s.vx * dx + s.vy * dy + s.vz * dz;
            wanted = Math.max(0, Math.min(1, 0.05 + (v - along) / speed));
        }
        double tc = c.wpAccel() / c.wpJerk();
        scaler += (wanted - scaler) * Math.min(1, dt / tc);
        double step = scaler * dt;
        leg.time = Math.min(leg.time + step, leg.curve.duration());
        if (leg.finished()) {
            finished = true;
        }
        if (fast && next != null) {
            double remaining = leg.remaining();
            if (!nextStarted) {
                if (leg.time >= leg.curve.decelStart() && remaining <= next.curve.accelEnd()
                        && turnFits(remaining, c)) {
                    nextStarted = true;
                    next.time = step;
                }
            } else {
                next.time = Math.min(next.time + step, next.curve.duration());
                if (next.time >= remaining) {
                    // Past the turn's mid-point: the waypoint is done.
                    finished = true;
                }
            }
        }
        evaluate();
    }

    /**
     * Tells whether starting the next leg now keeps the turn's mid-point (both legs evaluated
     * half the remaining time ahead) within WPNAV_RADIUS, slower than either leg and with less
     * than the corner acceleration (4.x's test before it overlaps two legs).
     */
    private boolean turnFits(double remaining, CopterConfig c) {
        double half = remaining / 2;
        leg.curve.eval(leg.time + half, a);
        next.curve.eval(half, b);
        double back = a[0] - leg.curve.length();
        double tx = leg.ux * back + next.ux * b[0];
        double ty = leg.uy * back + next.uy * b[0];
        double tz = leg.uz * back + next.uz * b[0];
        double wx = leg.ux * a[1] + next.ux * b[1];
        double wy = leg.uy * a[1] + next.uy * b[1];
        double wz = leg.uz * a[1] + next.uz * b[1];
        double qx = leg.ux * a[2] + next.ux * b[2];
        double qy = leg.uy * a[2] + next.uy * b[2];
        double qz = leg.uz * a[2] + next.uz * b[2];
        return Math.sqrt(tx * tx + ty * ty + tz * tz) < c.wpRadius()
                && Math.sqrt(wx * wx + wy * wy + wz * wz) < Math.min(leg.curve.peak(),
                        next.curve.peak())
                && Math.sqrt(qx * qx + qy * qy) < c.cornerAccelInUse()
                && Math.abs(qz) < c.accelZ();
    }

    private void evaluate() {
        leg.curve.eval(leg.time, a);
        px = leg.ox + leg.ux * a[0];
        py = leg.oy + leg.uy * a[0];
        pz = leg.oz + leg.uz * a[0];
        double sx = leg.ux * a[1];
        double sy = leg.uy * a[1];
        double sz = leg.uz * a[1];
        double qx = leg.ux * a[2];
        double qy = leg.uy * a[2];
        double qz = leg.uz * a[2];
        if (nextStarted) {
            next.curve.eval(next.time, b);
            px += next.ux * b[0];
            py += next.uy * b[0];
            pz += next.uz * b[0];
            sx += next.ux * b[1];
            sy += next.uy * b[1];
            sz += next.uz * b[1];
            qx += next.ux * b[2];
            qy += next.uy * b[2];
            qz += next.uz * b[2];
        }
        double s2 = scaler * scaler;
        vx = sx * scaler;
        vy = sy * scaler;
        vz = sz * scaler;
        ax = qx * s2;
        ay = qy * s2;
        az = qz * s2;
    }
}
