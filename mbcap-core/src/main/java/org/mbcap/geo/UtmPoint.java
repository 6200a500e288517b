package org.mbcap.geo;

/**
 * A position in the run's UTM plane: easting {@code x} and northing {@code y} in metres, and
 * {@code z}, the altitude in metres above the run's reference altitude.
 *
 * <p>MBCAP measures horizontal distances in this plane (paper §4.4: "horizontal distance
 * between the two UAV predicted locations") and altitude differences separately.
 *
 * @param x easting [m]
 * @param y northing [m]
 * @param z altitude above the run's reference [m]
 */
public record UtmPoint(double x, double y, double z) {

    /** Checks that every coordinate is a finite number. */
    public UtmPoint {
        if (!Double.isFinite(x) || !Double.isFinite(y) || !Double.isFinite(z)) {
            throw new IllegalArgumentException(
                    "UTM coordinates must be finite: (" + x + ", " + y + ", " + z + ")");
        }
    }

    /** Returns the horizontal (2-D) distance to {@code other} [m]. */
    public double distance2d(UtmPoint other) {
        double dx = other.x - x;
        double dy = other.y - y;
        return Math.sqrt(dx * dx + dy * dy);
    }

    /** Returns the 3-D distance to {@code other} [m]. */
    public double distance3d(UtmPoint other) {
        double dx = other.x - x;
        double dy = other.y - y;
        double dz = other.z - z;
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /** Returns the same horizontal position at altitude {@code newZ}. */
    public UtmPoint withZ(double newZ) {
        return new UtmPoint(x, y, newZ);
    }

    /**
     * Returns the point a fraction {@code t} of the way from this point to {@code to}, with
     * every coordinate (altitude included) interpolated linearly.
     */
    public UtmPoint interpolate(UtmPoint to, double t) {
        return new UtmPoint(x + (to.x - x) * t, y + (to.y - y) * t, z + (to.z - z) * t);
    }
}
