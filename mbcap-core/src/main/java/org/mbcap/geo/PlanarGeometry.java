package org.mbcap.geo;

import org.locationtech.jts.algorithm.Angle;
import org.locationtech.jts.algorithm.Distance;
import org.locationtech.jts.geom.Coordinate;

/**
 * Answers the planar questions the protocol asks of UTM points: where the foot of a
 * perpendicular falls, how far a point is from a segment, which way a segment points and how
 * sharply a path turns. Only {@code x} and {@code y} are used; {@code z} is carried along
 * where a point is returned.
 *
 * <p>Directions are mathematical angles: radians counter-clockwise from east (the +x axis),
 * so a positive turn is a turn to the left (reference §6, "positive for a left turn").
 */
public final class PlanarGeometry {

    private PlanarGeometry() {
    }

    /**
     * Returns the foot of the perpendicular from {@code p} onto the infinite line through
     * {@code a} and {@code b} (paper Eq. 3). Its {@code z} is interpolated along the line. If
     * {@code a} and {@code b} coincide, returns {@code a}.
     */
    public static UtmPoint footOnLine(UtmPoint p, UtmPoint a, UtmPoint b) {
        return a.interpolate(b, lineParameter(p, a, b));
    }

    /**
     * Returns the point of segment {@code ab} closest to {@code p}: the foot of the perpendicular
     * clamped to the segment's ends.
     */
    public static UtmPoint projectOntoSegment(UtmPoint p, UtmPoint a, UtmPoint b) {
        double t = lineParameter(p, a, b);
        return a.interpolate(b, Math.max(0.0, Math.min(1.0, t)));
    }

    /**
     * Returns where the foot of the perpendicular from {@code p} falls on line {@code ab}, as a
     * fraction of {@code ab}: 0 at {@code a}, 1 at {@code b}, outside 0..1 beyond the ends.
     * Returns 0 for a degenerate segment.
     */
    public static double lineParameter(UtmPoint p, UtmPoint a, UtmPoint b) {
        double dx = b.x() - a.x();
        double dy = b.y() - a.y();
        double len2 = dx * dx + dy * dy;
        if (len2 == 0.0) {
            return 0.0;
        }
        return ((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / len2;
    }

    /** Returns the horizontal distance from {@code p} to segment {@code ab} [m]. */
    public static double distanceToSegment(UtmPoint p, UtmPoint a, UtmPoint b) {
        return Distance.pointToSegment(xy(p), xy(a), xy(b));
    }

    /** Returns the horizontal distance from {@code p} to the infinite line through a, b [m]. */
    public static double distanceToLine(UtmPoint p, UtmPoint a, UtmPoint b) {
        if (a.x() == b.x() && a.y() == b.y()) {
            return p.distance2d(a);
        }
        return Distance.pointToLinePerpendicular(xy(p), xy(a), xy(b));
    }

    /**
     * Returns the direction of travel from {@code from} to {@code to} [rad], counter-clockwise
     * from east, in (-pi, pi]. Returns 0 when the points coincide.
     */
    public static double direction(UtmPoint from, UtmPoint to) {
        return Math.atan2(to.y() - from.y(), to.x() - from.x());
    }

    /**
     * Returns the signed turn at {@code b} of the path {@code a -> b -> c} [rad], in [-pi, pi]:
     * positive for a left turn, negative for a right turn, 0 for straight on.
     */
    public static double signedTurn(UtmPoint a, UtmPoint b, UtmPoint c) {
        return turnBetween(direction(a, b), direction(b, c));
    }

    /**
     * Returns the signed angle that turns direction {@code fromRad} onto {@code toRad},
     * wrapped to [-pi, pi] (positive counter-clockwise).
     */
    public static double turnBetween(double fromRad, double toRad) {
        return Angle.normalize(toRad - fromRad);
    }

    /**
     * Tells on which side of the directed line {@code a -> b} point {@code p} lies: the signed
     * turn from {@code a -> b} to {@code a -> p} (reference §6 "side"); positive means left.
     */
    public static double sideOf(UtmPoint p, UtmPoint a, UtmPoint b) {
        return turnBetween(direction(a, b), direction(a, p));
    }

    /**
     * Returns the compass heading from {@code from} to {@code to} [rad], clockwise from north,
     * in [0, 2 pi). Used where flight controllers speak headings (MAVLink {@code hdg}).
     */
    public static double compassHeading(UtmPoint from, UtmPoint to) {
        double h = Math.atan2(to.x() - from.x(), to.y() - from.y());
        return h < 0 ? h + 2 * Math.PI : h;
    }

    /**
     * Returns sqrt(dx² + dy²): what {@link Math#hypot} returns for the magnitudes of a UAV's
     * world, without its care for overflow, which costs several times more on hot paths.
     */
    public static double hypot(double dx, double dy) {
        return Math.sqrt(dx * dx + dy * dy);
    }

    private static Coordinate xy(UtmPoint p) {
        return new Coordinate(p.x(), p.y());
    }
}
