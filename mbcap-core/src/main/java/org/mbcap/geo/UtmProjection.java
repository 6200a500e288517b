package org.mbcap.geo;

import java.util.concurrent.ConcurrentHashMap;
import org.locationtech.proj4j.CRSFactory;
import org.locationtech.proj4j.CoordinateReferenceSystem;
import org.locationtech.proj4j.CoordinateTransform;
import org.locationtech.proj4j.CoordinateTransformFactory;
import org.locationtech.proj4j.ProjCoordinate;

/**
 * Converts between WGS-84 and one UTM zone, fixed for the whole run.
 *
 * <p>The zone comes from the run's first home position and never changes, so UAVs on both
 * sides of a zone edge still share one plane (reference Decision 4; the reference's beacon
 * carries no zone). Altitudes pass through unchanged: the caller decides their reference.
 *
 * <p>Instances are thread-safe.
 */
public final class UtmProjection {

    private static final CRSFactory CRS_FACTORY = new CRSFactory();
    private static final CoordinateTransformFactory TRANSFORMS = new CoordinateTransformFactory();
    private static final CoordinateReferenceSystem WGS84 =
            CRS_FACTORY.createFromParameters("WGS84", "+proj=longlat +datum=WGS84 +no_defs");

    private final int zone;
    private final boolean north;
    private final CoordinateTransform toUtm;
    private final CoordinateTransform toGeo;

    private UtmProjection(int zone, boolean north) {
        if (zone < 1 || zone > 60) {
            throw new IllegalArgumentException("UTM zone must be 1..60: " + zone);
        }
        this.zone = zone;
        this.north = north;
        CoordinateReferenceSystem utm = CRS_FACTORY.createFromParameters(
                "UTM" + zone + (north ? "N" : "S"),
                "+proj=utm +zone=" + zone + (north ? "" : " +south")
                        + " +datum=WGS84 +units=m +no_defs");
        this.toUtm = TRANSFORMS.createTransform(WGS84, utm);
        this.toGeo = TRANSFORMS.createTransform(utm, WGS84);
    }

    /**
     * The projections made so far, by zone and hemisphere: a status decoded every second names
     * its zone, and building a transform parses a CRS definition.
     */
    private static final ConcurrentHashMap<Integer, UtmProjection> MADE =
            new ConcurrentHashMap<>();

    /** Returns the projection for the given zone (1..60) and hemisphere. */
    public static UtmProjection of(int zone, boolean north) {
        if (zone < 1 || zone > 60) {
            throw new IllegalArgumentException("UTM zone must be 1..60: " + zone);
        }
        return MADE.computeIfAbsent(north ? zone : -zone, k -> new UtmProjection(zone, north));
    }

    /**
     * Returns the projection whose zone contains {@code home}: zone = floor((lon + 180) / 6) + 1,
     * as the reference computes it (§9.3, without the Norway and Svalbard exceptions).
     */
    public static UtmProjection forHome(GeoPoint home) {
        int zone = (int) Math.floor((home.longitudeDeg() + 180.0) / 6.0) + 1;
        return of(Math.min(zone, 60), home.latitudeDeg() >= 0);
    }

    /** Returns the UTM zone number, 1..60. */
    public int zone() {
        return zone;
    }

    /** Tells whether this is the northern-hemisphere variant of the zone. */
    public boolean north() {
        return north;
    }

    /** Projects {@code p}; its altitude becomes {@code z} unchanged. */
    public UtmPoint toUtm(GeoPoint p) {
        ProjCoordinate out = new ProjCoordinate();
        synchronized (toUtm) {
            toUtm.transform(new ProjCoordinate(p.longitudeDeg(), p.latitudeDeg()), out);
        }
        return new UtmPoint(out.x, out.y, p.altitude());
    }

    /** Returns the WGS-84 position of {@code p}; its {@code z} becomes the altitude unchanged. */
    public GeoPoint toGeo(UtmPoint p) {
        ProjCoordinate out = new ProjCoordinate();
        synchronized (toGeo) {
            toGeo.transform(new ProjCoordinate(p.x(), p.y()), out);
        }
        return new GeoPoint(out.y, out.x, p.z());
    }

    /** Two projections are equal when they are the same zone and hemisphere. */
    @Override
    public boolean equals(Object other) {
        return other instanceof UtmProjection p && p.zone == zone && p.north == north;
    }

    @Override
    public int hashCode() {
        return north ? zone : -zone;
    }

    @Override
    public String toString() {
        return "UTM zone " + zone + (north ? "N" : "S");
    }
}
