package org.mbcap.sim.copter;

/**
 * The reference of a circle around a point, as ArduCopter's AC_Circle gives it for a
 * LOITER_TURNS item: the angle starts where the copter meets the circle and turns at up to
 * CIRCLE_RATE (20 deg/s), no faster than min(WPNAV_SPEED, sqrt(0.5·WPNAV_ACCEL·r)) along the
 * circle, reaching that rate at max(WPNAV_ACCEL/r, 2 deg/s²) ({@code AC_Circle::calc_velocities},
 * AC_CIRCLE_ANGULAR_ACCEL_MIN); its turns are counted from there ({@code get_angle_total}).
 */
final class CircleNavigator {

    /** ArduCopter's CIRCLE_RATE default [rad/s]. */
    static final double RATE = Math.toRadians(20);
    /** AC_CIRCLE_ANGULAR_ACCEL_MIN [rad/s²]. */
    private static final double MIN_ANGULAR_ACCEL = Math.toRadians(2);

    private double cx;
    private double cy;
    private double radius;
    private double direction;
    private double angle;
    private double rate;
    private double maxRate;
    private double angularAccel;
    private double total;

    double px;
    double py;
    double vx;
    double vy;
    double ax;
    double ay;

    /**
     * Starts the circle around {@code (centreX, centreY)} at {@code radiusM} from the point of
     * it nearest {@code (fromX, fromY)}, at rest; behind a north-facing copter when it is at
     * the centre, as ArduCopter picks the point behind the vehicle.
     */
    void start(double centreX, double centreY, double radiusM, boolean counterClockwise,
            double fromX, double fromY, CopterConfig c) {
        cx = centreX;
        cy = centreY;
        radius = radiusM;
        direction = counterClockwise ? 1 : -1;
        double dx = fromX - cx;
        double dy = fromY - cy;
        angle = Math.hypot(dx, dy) < 1e-6 ? -Math.PI / 2 : Math.atan2(dy, dx);
        double speed = Math.min(c.wpSpeed(), Math.sqrt(0.5 * c.wpAccel() * radius));
        maxRate = Math.min(RATE, speed / radius);
        angularAccel = Math.max(c.wpAccel() / radius, MIN_ANGULAR_ACCEL);
        rate = 0;
        total = 0;
        compute(0);
    }

    /** Advances the reference by {@code dt} seconds. */
    void advance(double dt) {
        double accel = rate < maxRate ? Math.min(angularAccel, (maxRate - rate) / dt) : 0;
        rate += accel * dt;
        angle += direction * rate * dt;
        total += rate * dt;
        compute(accel);
    }

    /** Returns the turns flown since the start. */
    double turns() {
        return total / (2 * Math.PI);
    }

    /** Returns a point of the circle where the angle would start from {@code (x, y)}. */
    static double[] nearestPoint(double centreX, double centreY, double radiusM, double x,
            double y) {
        double dx = x - centreX;
        double dy = y - centreY;
        double d = Math.hypot(dx, dy);
        if (d < 1e-6) {
            return new double[] {centreX, centreY - radiusM};
        }
        return new double[] {centreX + dx / d * radiusM, centreY + dy / d * radiusM};
    }

    private void compute(double accel) {
        double cos = Math.cos(angle);
        double sin = Math.sin(angle);
        px = cx + radius * cos;
        py = cy + radius * sin;
        double tangential = direction * rate * radius;
        vx = -sin * tangential;
        vy = cos * tangential;
        double centripetal = rate * rate * radius;
        double along = direction * accel * radius;
        ax = -cos * centripetal - sin * along;
        ay = -sin * centripetal + cos * along;
    }
}
