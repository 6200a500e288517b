package org.mbcap.sim.copter;

import org.mbcap.geo.PlanarGeometry;

/**
 * ArduCopter 3.5's straight-line waypoint navigation (AC_WPNav 3.5 {@code
 * advance_wp_target_along_track}), written from its behaviour: an intermediate target moves
 * from the origin along the track, speeding up at twice WPNAV_ACCEL but never more than a leash
 * ahead of where the copter is along the track, and slowing into the destination unless the
 * waypoint is "fast". The position controller chases that target without velocity
 * feed-forward, so at speed the copter trails it by the leash (50 m at 10 m/s with WPNAV_ACCEL
 * 1 m/s²).
 *
 * <p>That one rule makes 3.5 fly as measured: the slow approach to cruise speed, the
 * MISSION_ITEM_REACHED of a fast waypoint about a leash before the copter gets there, corners cut
 * by metres to tens of metres, and the near-stop at sharp corners (the target waits at the
 * waypoint while the copter still moves away from the new track).
 */
final class LeashTrack {

    /** How far past a fast waypoint its target may run (WPNAV_WP_FAST_OVERSHOOT_MAX) [m]. */
    private static final double FAST_OVERSHOOT = 2.0;
    /** The slowest the target slows to before its destination (WPNAV_WP_TRACK_SPEED_MIN). */
    private static final double MIN_TRACK_SPEED = 0.5;

    private double ox;
    private double oy;
    private double oz;
    private double ux;
    private double uy;
    private double uz;
    private double length;
    private double desired;
    private double limitedSpeed;
    private double trackSpeed;
    private double trackAccel;
    private double trackLeash;
    private double slowDown;
    private boolean fast;
    private boolean slowing;
    private boolean reached;
    private boolean active;
    double dx;
    double dy;
    double dz;

    /** Tells whether the track has been flown recently, so a new leg starts at its target. */
    boolean active() {
        return active;
    }

    void deactivate() {
        active = false;
    }

    boolean reached() {
        return reached;
    }

    /**
     * Starts a leg from {@code (fx, fy, fz)} to {@code (tx, ty, tz)}; the target starts at the
     * origin with the copter's speed along the new track.
     */
    void start(double fx, double fy, double fz, double tx, double ty, double tz,
            boolean fastWaypoint, NavState s, PositionControl35 xy, CopterConfig c) {
        ox = fx;
        oy = fy;
        oz = fz;
        dx = tx;
        dy = ty;
        dz = tz;
        double ex = tx - fx;
        double ey = ty - fy;
        double ez = tz - fz;
        length = Math.sqrt(ex * ex + ey * ey + ez * ez);
        if (length > 1e-9) {
            ux = ex / length;
            uy = ey / length;
            uz = ez / length;
        } else {
            ux = 0;
            uy = 0;
            uz = 0;
        }
        limits(xy, c);
        desired = 0;
        reached = false;
        fast = fastWaypoint;
        slowing = false;
        active = true;
        double along = s.vx * ux + s.vy * uy + s.vz * uz;
        limitedSpeed = Math.max(0, Math.min(trackSpeed, along));
        xy.targetX = ox;
        xy.targetY = oy;
        xy.freezeFeedForward();
    }

    /** Recomputes the speed, acceleration and leash along the track (a speed change). */
    void limits(PositionControl35 xy, CopterConfig c) {
        xy.setLimits(c.wpSpeed(), c.wpAccel(), c.jerkXY());
        double h = PlanarGeometry.hypot(ux, uy);
        double v = Math.abs(uz);
        double speedZ = uz >= 0 ? c.climbSpeed() : c.descentSpeed();
        double leashZ = SqrtController.leash(speedZ, c.accelZ(), PositionControl35.POS_P);
        trackAccel = Double.MAX_VALUE;
        trackSpeed = Double.MAX_VALUE;
        trackLeash = Double.MAX_VALUE;
        if (h > 1e-9) {
            trackAccel = c.wpAccel() / h;
            trackSpeed = c.wpSpeed() / h;
            trackLeash = xy.leash() / h;
        }
        if (v > 1e-9) {
            trackAccel = Math.min(trackAccel, c.accelZ() / v);
            trackSpeed = Math.min(trackSpeed, speedZ / v);
            trackLeash = Math.min(trackLeash, leashZ / v);
        }
        if (trackAccel == Double.MAX_VALUE) {
            trackAccel = 0;
            trackSpeed = 0;
            trackLeash = 1;
        }
        slowDown = trackAccel > 0 ? trackSpeed * trackSpeed / (4 * trackAccel) : 0;
    }

    /**
     * Moves the intermediate target for a step of {@code dt} s and hands it to the controllers;
     * sets {@link #reached} when a fast waypoint's target arrives, or a slow one's target
     * arrives with the copter within WPNAV_RADIUS.
     */
    void advance(NavState s, double dt, PositionControl35 xy, VerticalControl z,
            CopterConfig c) {
        double cx = s.x - ox;
        double cy = s.y - oy;
        double cz = s.z - oz;
        double covered = cx * ux + cy * uy + cz * uz;
        double exy = PlanarGeometry.hypot(cx - ux * covered, cy - uy * covered);
        double ez = cz - uz * covered;
        double leashZ = SqrtController.leash(ez >= 0 ? c.climbSpeed() : c.descentSpeed(),
                c.accelZ(), PositionControl35.POS_P);
        double errorMax = Math.max(trackLeash * Math.abs(ez) / leashZ,
                trackLeash * exy / xy.leash());
        double slack = trackLeash > errorMax
                ? Math.sqrt(trackLeash * trackLeash - errorMax * errorMax) : 0;
        double desiredMax = covered + slack;
        boolean atLeash = desired > desiredMax;
        double along = s.vx * ux + s.vy * uy + s.vz * uz;
        double linear = trackAccel / PositionControl35.POS_P;
        if (along < -linear) {
            // Moving fast away from the destination: the target waits.
            limitedSpeed = 0;
        } else {
            if (!atLeash) {
                limitedSpeed += 2 * trackAccel * dt;
            }
            limitedSpeed = Math.max(0, Math.min(trackSpeed, limitedSpeed));
            if (!fast) {
                double toGo = length - desired;
                if (!slowing && toGo <= slowDown) {
                    slowing = true;
                }
                if (slowing) {
                    limitedSpeed = Math.min(limitedSpeed, slowDownSpeed(toGo, trackAccel));
                }
            }
            if (Math.abs(along) < linear) {
                limitedSpeed = Math.max(along - linear, Math.min(along + linear, limitedSpeed));
            }
        }
        if (!atLeash) {
            desired += limitedSpeed * dt;
            if (desired > desiredMax) {
                desired = desiredMax;
                limitedSpeed = Math.max(0, limitedSpeed - 2 * trackAccel * dt);
            }
        }
        desired = Math.max(0, Math.min(length + (fast ? FAST_OVERSHOOT : 0), desired));
        xy.targetX = ox + ux * desired;
        xy.targetY = oy + uy * desired;
        z.hold(oz + uz * desired);
        if (!reached && desired >= length) {
            if (fast) {
                reached = true;
            } else {
                double rx = s.x - dx;
                double ry = s.y - dy;
                double rz = s.z - dz;
                reached = Math.sqrt(rx * rx + ry * ry + rz * rz) <= c.wpRadius();
            }
        }
    }

    /** The speed the target may have {@code toGo} before the destination (3.5's sqrt(4·a·d)). */
    private static double slowDownSpeed(double toGo, double accel) {
        if (toGo <= 0) {
            return MIN_TRACK_SPEED;
        }
        return Math.max(MIN_TRACK_SPEED, Math.sqrt(toGo * 4 * accel));
    }

    /** Returns the intermediate target's altitude. */
    double targetZ() {
        return oz + uz * desired;
    }
}
