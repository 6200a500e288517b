package org.mbcap.companion;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.Optional;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;

/** The JSON the commands print with {@code --json}: one compact object a line. */
final class Json {

    private static final ObjectMapper MAPPER = new ObjectMapper();

    private Json() {
    }

    /** Returns a new empty object; its {@code toString()} is compact JSON. */
    static ObjectNode object() {
        return MAPPER.createObjectNode();
    }

    /** Returns a new empty array. */
    static ArrayNode array() {
        return MAPPER.createArrayNode();
    }

    /**
     * Puts a position as a person reads it: {@code "position": {"lat", "lon", "alt"}} (alt in
     * metres above the run's reference altitude), null when unknown or without its zone; and
     * the UTM coordinates beside their zone, {@code "utm": {"zone": "30N", "easting",
     * "northing"}} (zone null when unknown), null without a position.
     */
    static void position(ObjectNode o, Optional<UtmPoint> position,
            Optional<UtmProjection> plane) {
        if (position.isEmpty()) {
            o.putNull("position");
            o.putNull("utm");
            return;
        }
        UtmPoint p = position.get();
        if (plane.isPresent()) {
            GeoPoint g = plane.get().toGeo(p);
            ObjectNode at = o.putObject("position");
            at.put("lat", g.latitudeDeg());
            at.put("lon", g.longitudeDeg());
            at.put("alt", p.z());
        } else {
            o.putNull("position");
        }
        ObjectNode utm = o.putObject("utm");
        if (plane.isPresent()) {
            utm.put("zone", zone(plane.get()));
        } else {
            utm.putNull("zone");
        }
        utm.put("easting", p.x());
        utm.put("northing", p.y());
    }

    /** Names a UTM zone as people write it: "30N", "55S". */
    static String zone(UtmProjection plane) {
        return plane.zone() + (plane.north() ? "N" : "S");
    }
}
