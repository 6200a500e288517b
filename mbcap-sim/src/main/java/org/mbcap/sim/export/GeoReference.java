package org.mbcap.sim.export;

import java.util.Objects;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;

/**
 * Ties the run's UTM plane to the globe: the fixed-zone projection and the reference altitude
 * that every {@code z} is measured from, for the exports in longitude, latitude and altitude.
 *
 * @param projection the run's projection (one UTM zone for the whole run)
 * @param referenceAltitude the altitude z = 0 stands for [m], the same datum as the missions'
 */
public record GeoReference(UtmProjection projection, double referenceAltitude) {

    /** Checks that the reference altitude is finite. */
    public GeoReference {
        Objects.requireNonNull(projection, "projection");
        if (!Double.isFinite(referenceAltitude)) {
            throw new IllegalArgumentException("reference altitude must be finite: "
                    + referenceAltitude);
        }
    }

    /** Returns the WGS-84 position of {@code p}, its altitude being z + the reference. */
    public GeoPoint toGeo(UtmPoint p) {
        return projection.toGeo(p.withZ(p.z() + referenceAltitude));
    }
}
