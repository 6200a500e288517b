package org.mbcap.sim.export;

import java.util.ArrayList;
import java.util.List;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.simplify.DouglasPeuckerSimplifier;
import org.mbcap.geo.UtmPoint;

/**
 * Thins a path for drawing: first drops points closer than the tolerance to the last kept one
 * (radial distance), then runs Douglas-Peucker (JTS {@link DouglasPeuckerSimplifier}); if the
 * result is still over the point budget the tolerance is doubled until it fits. Works in the
 * horizontal plane; the first and last points are always kept.
 */
final class TrackSimplifier {

    private static final GeometryFactory GEOMETRY = new GeometryFactory();
    private static final int MAX_DOUBLINGS = 30;

    private TrackSimplifier() {
    }

    /**
     * Returns {@code path} simplified to within {@code tolerance} metres, in at most {@code
     * maxPoints} points (at least 2).
     */
    static List<UtmPoint> simplify(List<UtmPoint> path, double tolerance, int maxPoints) {
        if (!(tolerance > 0) || maxPoints < 2) {
            throw new IllegalArgumentException("need tolerance > 0 and maxPoints >= 2: "
                    + tolerance + ", " + maxPoints);
        }
        List<UtmPoint> result = path;
        double tol = tolerance;
        for (int i = 0; i <= MAX_DOUBLINGS; i++) {
            result = douglasPeucker(radial(path, tol), tol);
            if (result.size() <= maxPoints) {
                return result;
            }
            tol *= 2;
        }
        return decimate(result, maxPoints);
    }

    /** Keeps the first point, every point at least {@code tol} from the last kept, the last. */
    static List<UtmPoint> radial(List<UtmPoint> path, double tol) {
        if (path.isEmpty()) {
            return List.of();
        }
        List<UtmPoint> kept = new ArrayList<>();
        for (UtmPoint p : path) {
            if (kept.isEmpty() || kept.get(kept.size() - 1).distance2d(p) >= tol) {
                kept.add(p);
            }
        }
        UtmPoint last = path.get(path.size() - 1);
        if (kept.get(kept.size() - 1) != last) {
            if (kept.size() > 1) {
                kept.set(kept.size() - 1, last);
            } else {
                kept.add(last);
            }
        }
        return kept;
    }

    private static List<UtmPoint> douglasPeucker(List<UtmPoint> path, double tol) {
        if (path.size() <= 2) {
            return path;
        }
        Coordinate[] coordinates = new Coordinate[path.size()];
        for (int i = 0; i < path.size(); i++) {
            UtmPoint p = path.get(i);
            coordinates[i] = new Coordinate(p.x(), p.y(), p.z());
        }
        Geometry simplified = DouglasPeuckerSimplifier.simplify(
                GEOMETRY.createLineString(coordinates), tol);
        List<UtmPoint> out = new ArrayList<>();
        for (Coordinate c : simplified.getCoordinates()) {
            out.add(new UtmPoint(c.x, c.y, Double.isNaN(c.getZ()) ? 0 : c.getZ()));
        }
        return out.size() >= 2 ? out : List.of(path.get(0), path.get(path.size() - 1));
    }

    private static List<UtmPoint> decimate(List<UtmPoint> path, int maxPoints) {
        List<UtmPoint> out = new ArrayList<>(maxPoints);
        double stride = (path.size() - 1) / (double) (maxPoints - 1);
        for (int i = 0; i < maxPoints; i++) {
            out.add(path.get((int) Math.round(i * stride)));
        }
        return out;
    }
}
