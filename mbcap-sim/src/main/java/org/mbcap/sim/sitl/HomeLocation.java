package org.mbcap.sim.sitl;

import java.util.Locale;
import org.mbcap.geo.GeoPoint;

/**
 * Where a virtual copter boots: SITL's {@code --home lat,lon,alt,heading} (mavlink-notes §2.2).
 *
 * @param latitudeDeg latitude [deg]
 * @param longitudeDeg longitude [deg]
 * @param altitude ground altitude above mean sea level [m]
 * @param headingDeg the way the copter faces on the ground [deg], clockwise from north
 */
public record HomeLocation(double latitudeDeg, double longitudeDeg, double altitude,
        double headingDeg) {

    /** SITL's default home, CMAC airfield near Canberra (ArduPilot's locations.txt). */
    public static final HomeLocation CMAC = new HomeLocation(-35.363261, 149.165230, 584, 353);

    /** Checks the ranges. */
    public HomeLocation {
        new GeoPoint(latitudeDeg, longitudeDeg, altitude);
        if (!(Math.abs(latitudeDeg) <= 84)) {
            throw new IllegalArgumentException("latitude must be within -84..84 deg (UTM): "
                    + latitudeDeg);
        }
        if (!Double.isFinite(headingDeg)) {
            throw new IllegalArgumentException("heading must be finite: " + headingDeg);
        }
    }

    /**
     * Parses {@code lat,lon,alt,heading} (heading optional, 0 by default), as SITL takes it.
     *
     * @throws IllegalArgumentException naming what is wrong
     */
    public static HomeLocation parse(String text) {
        String[] parts = text == null ? new String[0] : text.split(",", -1);
        if (parts.length < 3 || parts.length > 4) {
            throw new IllegalArgumentException("home must be lat,lon,alt[,heading], e.g. "
                    + "-35.363261,149.165230,584,353: '" + text + "'");
        }
        double[] v = new double[4];
        for (int i = 0; i < parts.length; i++) {
            try {
                v[i] = Double.parseDouble(parts[i].trim());
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("home field " + (i + 1) + " is not a number: '"
                        + parts[i].trim() + "' in '" + text + "'");
            }
        }
        return new HomeLocation(v[0], v[1], v[2], v[3]);
    }

    /** Returns the position, altitude above mean sea level. */
    public GeoPoint point() {
        return new GeoPoint(latitudeDeg, longitudeDeg, altitude);
    }

    /** Returns this home moved to {@code p} (altitude MSL), facing the same way. */
    public HomeLocation at(GeoPoint p) {
        return new HomeLocation(p.latitudeDeg(), p.longitudeDeg(), p.altitude(), headingDeg);
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "%.7f,%.7f,%.2f,%.1f", latitudeDeg, longitudeDeg,
                altitude, headingDeg);
    }
}
