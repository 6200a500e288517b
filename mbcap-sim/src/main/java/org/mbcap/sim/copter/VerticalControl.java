package org.mbcap.sim.copter;

/**
 * The altitude loop both generations share (AC_PosControl's z axis): a square-root position
 * loop (gain PSC_POSZ_P 1, WPNAV_ACCEL_Z) bounded by WPNAV_SPEED_UP/DN, plus the navigator's
 * feed-forward, then the velocity loop (PSC_VELZ_P 5). In LAND it flies a descent rate instead.
 */
final class VerticalControl {

    private static final double POS_Z_P = 1.0;
    private static final double VEL_Z_P = 5.0;

    private double targetZ;
    private double ffVel;
    private double ffAccel;
    private boolean descending;
    private double rate;

    /** Holds altitude {@code z} without feed-forward. */
    void hold(double z) {
        targetZ = z;
        ffVel = 0;
        ffAccel = 0;
        descending = false;
    }

    /** Tracks {@code z} with velocity and acceleration feed-forward. */
    void track(double z, double vel, double accel) {
        targetZ = z;
        ffVel = vel;
        ffAccel = accel;
        descending = false;
    }

    /** Descends at {@code rate} [m/s, positive down] until told otherwise. */
    void descend(double descentRate) {
        descending = true;
        rate = descentRate;
    }

    boolean descending() {
        return descending;
    }

    double targetZ() {
        return targetZ;
    }

    /**
     * Returns the altitude the copter stops at if it levels off now, from its climb rate and
     * WPNAV_ACCEL_Z (3.5's and 4.x's stopping point on z).
     */
    static double stoppingAltitude(NavState s, CopterConfig c) {
        double v = s.vz;
        double a = c.accelZ();
        if (Math.abs(v) < a / POS_Z_P) {
            return s.z + v / POS_Z_P;
        }
        double d = a / (2 * POS_Z_P * POS_Z_P) + v * v / (2 * a);
        return s.z + Math.copySign(d, v);
    }

    /** Returns the vertical acceleration to command for state {@code s} [m/s²]. */
    double accel(NavState s, CopterConfig c) {
        if (descending) {
            double a = VEL_Z_P * (-rate - s.vz);
            return Math.max(-c.accelZ(), Math.min(c.accelZ(), a));
        }
        double correction = SqrtController.output(targetZ - s.z, POS_Z_P, c.accelZ(), 0);
        double v = ffVel + correction;
        v = Math.max(-c.descentSpeed(), Math.min(c.climbSpeed(), v));
        return ffAccel + VEL_Z_P * (v - s.vz);
    }
}
