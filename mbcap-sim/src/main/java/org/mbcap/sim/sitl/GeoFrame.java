package org.mbcap.sim.sitl;

import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;

/**
 * How the virtual copters' plane maps to the WGS-84 positions MAVLink speaks: one UTM zone for
 * the whole server, the zone of the first copter's home (architecture.md, "Geography": the zone
 * is fixed per run, so copters across a zone edge still share one plane), and plane z = 0 at
 * the first home's altitude above mean sea level. Thread-safe.
 */
public final class GeoFrame {

    private final UtmProjection projection;
    private final double referenceAltitude;

    /** Creates the frame whose origin of altitude and UTM zone come from {@code first}. */
    public GeoFrame(HomeLocation first) {
        this.projection = UtmProjection.forHome(first.point());
        this.referenceAltitude = first.altitude();
    }

    /** Returns the projection, for code that shares this plane. */
    public UtmProjection projection() {
        return projection;
    }

    /** Returns the altitude above mean sea level of plane z = 0 [m]. */
    public double referenceAltitude() {
        return referenceAltitude;
    }

    /** Returns {@code p} (altitude above mean sea level) in the plane. */
    public UtmPoint toPlane(GeoPoint p) {
        UtmPoint u = projection.toUtm(p);
        return new UtmPoint(u.x(), u.y(), p.altitude() - referenceAltitude);
    }

    /** Returns the WGS-84 position of {@code p}, altitude above mean sea level. */
    public GeoPoint toGeo(UtmPoint p) {
        GeoPoint g = projection.toGeo(p);
        return new GeoPoint(g.latitudeDeg(), g.longitudeDeg(), p.z() + referenceAltitude);
    }

    /**
     * Returns the local north-east-down frame at {@code origin} (ArduPilot's EKF origin, which
     * is the home a copter boots at).
     */
    public LocalFrame localFrame(UtmPoint origin) {
        GeoPoint g = toGeo(origin);
        double step = 1e-4;
        UtmPoint north = toPlane(new GeoPoint(g.latitudeDeg() + step, g.longitudeDeg(),
                g.altitude()));
        UtmPoint east = toPlane(new GeoPoint(g.latitudeDeg(), g.longitudeDeg() + step,
                g.altitude()));
        return new LocalFrame(origin, north.x() - origin.x(), north.y() - origin.y(),
                east.x() - origin.x(), east.y() - origin.y());
    }
}
