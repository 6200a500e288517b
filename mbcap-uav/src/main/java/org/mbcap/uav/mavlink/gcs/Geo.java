package org.mbcap.uav.mavlink.gcs;

import java.util.Optional;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.uav.mavlink.MavlinkCopter;

/** Turns a position of the run's UTM plane into latitude, longitude and metres above sea level. */
@FunctionalInterface
public interface Geo {

    /** Returns where {@code p} is, or empty while the plane is not known yet. */
    Optional<GeoPoint> toGeo(UtmPoint p);

    /** The plane of a simulation: {@code projection}, z above {@code referenceAltitude} [m MSL]. */
    static Geo fixed(UtmProjection projection, double referenceAltitude) {
        return p -> {
            GeoPoint g = projection.toGeo(p);
            return Optional.of(new GeoPoint(g.latitudeDeg(), g.longitudeDeg(),
                    referenceAltitude + p.z()));
        };
    }

    /** The plane of a flight controller: fixed from its home, z above the home. */
    static Geo of(MavlinkCopter copter) {
        return p -> copter.projection().flatMap(pr -> copter.home().map(h -> {
            GeoPoint g = pr.toGeo(p);
            return new GeoPoint(g.latitudeDeg(), g.longitudeDeg(), h.altitude() + p.z());
        }));
    }
}
