package org.mbcap.geo;

/**
 * A WGS-84 position: latitude and longitude in degrees, altitude in metres.
 *
 * <p>Which altitude (above mean sea level, or relative to home) is up to the producer; the
 * mission formats say so per item through their frame.
 *
 * @param latitudeDeg latitude [deg], -90..90
 * @param longitudeDeg longitude [deg], -180..180
 * @param altitude altitude [m]
 */
public record GeoPoint(double latitudeDeg, double longitudeDeg, double altitude) {

    /** Checks ranges, so a swapped latitude and longitude fails where it was made. */
    public GeoPoint {
        if (!(latitudeDeg >= -90 && latitudeDeg <= 90)) {
            throw new IllegalArgumentException("latitude must be within -90..90 deg: "
                    + latitudeDeg);
        }
        if (!(longitudeDeg >= -180 && longitudeDeg <= 180)) {
            throw new IllegalArgumentException("longitude must be within -180..180 deg: "
                    + longitudeDeg);
        }
        if (!Double.isFinite(altitude)) {
            throw new IllegalArgumentException("altitude must be finite: " + altitude);
        }
    }
}
