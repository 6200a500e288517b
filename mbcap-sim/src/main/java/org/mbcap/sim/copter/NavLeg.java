package org.mbcap.sim.copter;

import org.mbcap.geo.PlanarGeometry;

/**
 * One straight 3-D piece of the navigation reference: an {@link SCurve} along the line from
 * {@code origin} toward a target, with its own clock. Horizontal limits apply to the
 * horizontal part of the motion and vertical limits (WPNAV_SPEED_UP/DN, WPNAV_ACCEL_Z,
 * PSC_JERK_Z) to the vertical part, so a climbing leg is as fast as the tighter of the two
 * allows, as ArduCopter's 3-D S-curves are.
 */
final class NavLeg {

    private static final double EPS = 1e-6;

    final double ox;
    final double oy;
    final double oz;
    final double ux;
    final double uy;
    final double uz;
    final SCurve curve;
    final boolean blendOut;
    double time;
    boolean turnSignalled;

    private NavLeg(double ox, double oy, double oz, double ux, double uy, double uz,
            SCurve curve, boolean blendOut) {
        this.ox = ox;
        this.oy = oy;
        this.oz = oz;
        this.ux = ux;
        this.uy = uy;
        this.uz = uz;
        this.curve = curve;
        this.blendOut = blendOut;
    }

    /**
     * Plans a leg from rest at the origin to rest at the target (or into a corner blend when
     * {@code blendOut}), at horizontal speed {@code speed}, ramping up with horizontal
     * acceleration {@code accelIn} and down with {@code accelOut}.
     */
    static NavLeg toward(double ox, double oy, double oz, double tx, double ty, double tz,
            double speed, double accelIn, double accelOut, boolean blendOut, CopterConfig c) {
        double dx = tx - ox;
        double dy = ty - oy;
        double dz = tz - oz;
        double len = Math.sqrt(dx * dx + dy * dy + dz * dz);
        if (len < EPS) {
            return new NavLeg(ox, oy, oz, 0, 0, 0, SCurve.plan(0, 1, 1, 1, 1), blendOut);
        }
        double h = PlanarGeometry.hypot(dx, dy);
        double vz = dz > 0 ? c.climbSpeed() : c.descentSpeed();
        double v = limit(speed, vz, h, dz, len);
        double ain = limit(accelIn, c.accelZ(), h, dz, len);
        double aout = limit(accelOut, c.accelZ(), h, dz, len);
        double jerk = limit(c.wpJerk(), c.jerkZ(), h, dz, len);
        return new NavLeg(ox, oy, oz, dx / len, dy / len, dz / len,
                SCurve.plan(len, v, ain, aout, jerk), blendOut);
    }

    /**
     * Plans the stop of a reference moving at velocity {@code (vx, vy, vz)} from {@code (px,
     * py, pz)}, with the WPNAV limits: where a new leg starts from when the copter changes
     * course while moving (ArduCopter starts it from the stopping point).
     */
    static NavLeg stop(double px, double py, double pz, double vx, double vy, double vz,
            CopterConfig c) {
        double speed = Math.sqrt(vx * vx + vy * vy + vz * vz);
        double h = PlanarGeometry.hypot(vx, vy);
        double accel = limit(c.wpAccel(), c.accelZ(), h, vz, speed);
        double jerk = limit(c.wpJerk(), c.jerkZ(), h, vz, speed);
        return new NavLeg(px, py, pz, vx / speed, vy / speed, vz / speed,
                SCurve.stop(speed, accel, jerk), false);
    }

    /** Scales a horizontal and a vertical limit to the leg's 3-D direction; keeps the tighter. */
    private static double limit(double horizontal, double vertical, double h, double dz,
            double len) {
        double lim = Double.MAX_VALUE;
        if (h > EPS) {
            lim = Math.min(lim, horizontal * len / h);
        }
        if (Math.abs(dz) > EPS) {
            lim = Math.min(lim, vertical * len / Math.abs(dz));
        }
        return lim;
    }

    double targetX() {
        return ox + ux * curve.length();
    }

    double targetY() {
        return oy + uy * curve.length();
    }

    double targetZ() {
        return oz + uz * curve.length();
    }

    boolean finished() {
        return time >= curve.duration();
    }
}
