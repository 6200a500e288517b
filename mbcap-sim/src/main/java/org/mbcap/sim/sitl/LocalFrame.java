package org.mbcap.sim.sitl;

import org.mbcap.geo.UtmPoint;

/**
 * A north-east-down frame at an origin of the plane: LOCAL_POSITION_NED, the velocities of
 * GLOBAL_POSITION_INT and SET_POSITION_TARGET_LOCAL_NED. UTM grid north differs from true north
 * by the meridian convergence (up to a few degrees at a zone's edge), so the axes are the true
 * north and east directions at the origin, one plane metre taken as one metre.
 */
public final class LocalFrame {

    private final UtmPoint origin;
    private final double nx;
    private final double ny;
    private final double ex;
    private final double ey;
    private final double det;

    LocalFrame(UtmPoint origin, double northX, double northY, double eastX, double eastY) {
        this.origin = origin;
        double n = Math.hypot(northX, northY);
        double e = Math.hypot(eastX, eastY);
        this.nx = northX / n;
        this.ny = northY / n;
        this.ex = eastX / e;
        this.ey = eastY / e;
        this.det = nx * ey - ny * ex;
    }

    /** Returns the origin in the plane. */
    public UtmPoint origin() {
        return origin;
    }

    /** Returns the north, east and down offsets of {@code p} from the origin [m]. */
    public Ned toNed(UtmPoint p) {
        return vectorToNed(p.x() - origin.x(), p.y() - origin.y(), p.z() - origin.z());
    }

    /** Returns a plane vector (east-ish x, north-ish y, up z) in north, east, down. */
    public Ned vectorToNed(double dx, double dy, double up) {
        // Solve d = N·n + E·e for N and E (the two axes are not exactly orthogonal in UTM).
        double north = (dx * ey - dy * ex) / det;
        double east = (nx * dy - ny * dx) / det;
        return new Ned(north, east, -up);
    }

    /** Returns the plane point {@code ned} away from the origin. */
    public UtmPoint fromNed(Ned ned) {
        return offset(origin, ned);
    }

    /** Returns the plane point {@code ned} away from {@code from}. */
    public UtmPoint offset(UtmPoint from, Ned ned) {
        return new UtmPoint(from.x() + ned.north() * nx + ned.east() * ex,
                from.y() + ned.north() * ny + ned.east() * ey, from.z() - ned.down());
    }

    /** Returns the compass heading of a plane direction [rad], clockwise from true north. */
    public double heading(double dx, double dy) {
        Ned v = vectorToNed(dx, dy, 0);
        double h = Math.atan2(v.east(), v.north());
        return h < 0 ? h + 2 * Math.PI : h;
    }

    /**
     * A vector in north, east, down [m or m/s].
     *
     * @param north towards true north
     * @param east towards true east
     * @param down downwards
     */
    public record Ned(double north, double east, double down) {
    }
}
