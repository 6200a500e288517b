package org.mbcap.sim.copter;

/**
 * Produces the position, velocity and acceleration reference the copter tracks in AUTO,
 * GUIDED and RTL: a chain of {@link NavLeg}s whose S-curves are superposed where they overlap.
 *
 * <p>This is ArduCopter 4.x's way of turning at a "fast" waypoint (mavlink-notes §2.7,
 * {@code SCurve::advance_target_along_track}): the next leg starts accelerating from rest at
 * the moment this leg starts to ramp down, and the reference is the sum of both, so the
 * velocity swings smoothly from one leg's direction to the next and the path cuts the corner.
 * How much it cuts depends on the ramps' acceleration, which {@link CornerPlanner} chooses. A
 * course change while moving works the same way: a stop leg along the current velocity plus a
 * new leg from the stopping point.
 *
 * <p>Allocation-free per step; legs are allocated only when planned.
 */
final class WaypointNavigator {

    private static final int MAX_LEGS = 4;

    private final NavLeg[] legs = new NavLeg[MAX_LEGS];
    private final double[] eval = new double[3];
    private int count;
    private double baseX;
    private double baseY;
    private double baseZ;
    private boolean turnStarted;

    double px;
    double py;
    double pz;
    double vx;
    double vy;
    double vz;
    double ax;
    double ay;
    double az;

    /**
     * Drops every leg and starts the reference at {@code (x, y, z)} moving at {@code (vx0,
     * vy0, vz0)}; a moving start gets a stop leg, from whose end the next leg departs.
     */
    void reset(double x, double y, double z, double vx0, double vy0, double vz0,
            CopterConfig c) {
        count = 0;
        turnStarted = false;
        baseX = x;
        baseY = y;
        baseZ = z;
        if (Math.sqrt(vx0 * vx0 + vy0 * vy0 + vz0 * vz0) > 1e-3) {
            legs[count++] = NavLeg.stop(x, y, z, vx0, vy0, vz0, c);
        }
        compute();
    }

    /**
     * Appends a leg from the end of the chain to {@code (tx, ty, tz)} that starts now,
     * superposed on whatever is still ramping down.
     */
    void flyTo(double tx, double ty, double tz, double speed, double accelIn, double accelOut,
            boolean blendOut, CopterConfig c) {
        if (count == MAX_LEGS) {
            foldFirst();
        }
        NavLeg leg = NavLeg.toward(endX(), endY(), endZ(), tx, ty, tz, speed, accelIn,
                accelOut, blendOut, c);
        legs[count++] = leg;
        compute();
    }

    /** Advances every leg's clock by {@code dt} [s] of reference time and updates the outputs. */
    void advance(double dt) {
        for (int i = 0; i < count; i++) {
            legs[i].time += dt;
        }
        if (count > 0) {
            NavLeg current = legs[count - 1];
            if (current.blendOut && !current.turnSignalled
                    && current.time >= current.curve.rampDownStart()) {
                current.turnSignalled = true;
                turnStarted = true;
            }
        }
        while (count > 0 && legs[0].finished()) {
            foldFirst();
        }
        compute();
    }

    /** Tells, once, that the newest leg has started its ramp into the next leg. */
    boolean takeTurnStarted() {
        boolean t = turnStarted;
        turnStarted = false;
        return t;
    }

    /** Tells whether every leg is done: the reference rests at the end of the chain. */
    boolean done() {
        return count == 0;
    }

    /** Returns the x of the end of the chain (the last target) [m]. */
    double endX() {
        return count == 0 ? baseX : legs[count - 1].targetX();
    }

    double endY() {
        return count == 0 ? baseY : legs[count - 1].targetY();
    }

    double endZ() {
        return count == 0 ? baseZ : legs[count - 1].targetZ();
    }

    /** Returns the length of the reference velocity [m/s]. */
    double speed() {
        return Math.sqrt(vx * vx + vy * vy + vz * vz);
    }

    private void foldFirst() {
        NavLeg first = legs[0];
        baseX = first.targetX();
        baseY = first.targetY();
        baseZ = first.targetZ();
        for (int i = 1; i < count; i++) {
            legs[i - 1] = legs[i];
        }
        legs[--count] = null;
    }

    private void compute() {
        double x = baseX;
        double y = baseY;
        double z = baseZ;
        double sx = 0;
        double sy = 0;
        double sz = 0;
        double qx = 0;
        double qy = 0;
        double qz = 0;
        for (int i = 0; i < count; i++) {
            NavLeg leg = legs[i];
            leg.curve.eval(leg.time, eval);
            x += leg.ux * eval[0];
            y += leg.uy * eval[0];
            z += leg.uz * eval[0];
            sx += leg.ux * eval[1];
            sy += leg.uy * eval[1];
            sz += leg.uz * eval[1];
            qx += leg.ux * eval[2];
            qy += leg.uy * eval[2];
            qz += leg.uz * eval[2];
        }
        px = x;
        py = y;
        pz = z;
        vx = sx;
        vy = sy;
        vz = sz;
        ax = qx;
        ay = qy;
        az = qz;
    }
}
