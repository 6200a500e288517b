package org.mbcap.sim.copter;

import org.mbcap.geo.PlanarGeometry;

/**
 * One straight 3-D leg of 4.x's waypoint navigation: an {@link SCurve} along the line from
 * {@code origin} to a destination, with its own clock. Horizontal limits apply to the
 * horizontal part of the motion and vertical limits (WPNAV_SPEED_UP/DN, WPNAV_ACCEL_Z,
 * PSC_JERK_Z) to the vertical part, so a climbing leg is as fast as the tighter of the two
 * allows, as 4.x's S-curves are.
 */
final class SCurveLeg {

    private static final double EPS = 1e-6;

    final double ox;
    final double oy;
    final double oz;
    final double ux;
    final double uy;
    final double uz;
    final SCurve curve;
    double time;

    private SCurveLeg(double ox, double oy, double oz, double ux, double uy, double uz,
            SCurve curve) {
        this.ox = ox;
        this.oy = oy;
        this.oz = oz;
        this.ux = ux;
        this.uy = uy;
        this.uz = uz;
        this.curve = curve;
    }

    /**
     * Plans a leg from {@code (ox, oy, oz)} to {@code (tx, ty, tz)} entered at speed {@code
     * start} along it, with jerk onset {@code tj}.
     */
    static SCurveLeg between(double ox, double oy, double oz, double tx, double ty, double tz,
            double start, CopterConfig c, double tj) {
        double dx = tx - ox;
        double dy = ty - oy;
        double dz = tz - oz;
        double len = Math.sqrt(dx * dx + dy * dy + dz * dz);
        if (len < EPS) {
            return new SCurveLeg(ox, oy, oz, 0, 0, 0, SCurve.plan(0, 0, 1, 1, 1, tj));
        }
        double h = PlanarGeometry.hypot(dx, dy);
        double vz = dz > 0 ? c.climbSpeed() : c.descentSpeed();
        double speed = limit(c.wpSpeed(), vz, h, dz, len);
        double accel = limit(c.wpAccel(), c.accelZ(), h, dz, len);
        double jerk = limit(c.wpJerk(), c.jerkZ(), h, dz, len);
        return new SCurveLeg(ox, oy, oz, dx / len, dy / len, dz / len,
                SCurve.plan(len, start, speed, accel, jerk, tj));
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

    double remaining() {
        return curve.duration() - time;
    }
}
