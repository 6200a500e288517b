package org.mbcap.sim.export;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import java.io.IOException;
import java.io.Writer;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.log.AtomicFiles;

/**
 * Writes a run as a GeoJSON FeatureCollection (RFC 7946), streamed with Jackson so a large
 * fleet needs no document in memory.
 *
 * <p>Features, in this order: per UAV a LineString of the flown path (consecutive repeated
 * positions dropped), then per UAV a LineString of the planned path, then a Point per marker.
 * Path properties: {@code uav} (id), {@code label}, {@code kind} ("flown" or "planned") and
 * {@code plannedSpeed} [m/s]; marker properties: {@code kind} "marker", {@code marker} (the
 * {@link MarkerKind} name), {@code label}, {@code t} [s], {@code uavs} and {@code note}.
 * Positions are [longitude, latitude, altitude] (RFC 7946 §3.1.1), with 8 decimals for degrees
 * (about 1 mm) and the altitude absolute, reference altitude plus z. A path with a single
 * distinct position becomes a Point; one with none is left out.
 */
public final class GeoJsonWriter {

    private static final JsonFactory JSON = new JsonFactory();

    private GeoJsonWriter() {
    }

    /** Writes the FeatureCollection to {@code file}, UTF-8, replacing it. */
    public static void write(List<UavTrack> tracks, List<Marker> markers, GeoReference geo,
            Path file) throws IOException {
        AtomicFiles.write(file, out -> {
            try (JsonGenerator json = JSON.createGenerator(out, JsonEncoding.UTF8)) {
                write(tracks, markers, geo, json);
            }
        }, false);
    }

    /** Writes the FeatureCollection to {@code out}, which is flushed and left open. */
    public static void write(List<UavTrack> tracks, List<Marker> markers, GeoReference geo,
            Writer out) throws IOException {
        JsonGenerator json = JSON.createGenerator(out);
        json.disable(JsonGenerator.Feature.AUTO_CLOSE_TARGET);
        write(tracks, markers, geo, json);
        json.close();
    }

    private static void write(List<UavTrack> tracks, List<Marker> markers, GeoReference geo,
            JsonGenerator json) throws IOException {
        json.writeStartObject();
        json.writeStringField("type", "FeatureCollection");
        json.writeArrayFieldStart("features");
        for (UavTrack track : tracks) {
            List<UtmPoint> flown = new ArrayList<>(track.flown().size());
            for (TrackPoint p : track.flown()) {
                flown.add(p.position());
            }
            path(json, track, "flown", flown, geo);
        }
        for (UavTrack track : tracks) {
            path(json, track, "planned", track.plannedPath(), geo);
        }
        for (Marker m : markers) {
            marker(json, m, geo);
        }
        json.writeEndArray();
        json.writeEndObject();
        json.writeRaw('\n');
    }

    private static void path(JsonGenerator json, UavTrack track, String kind,
            List<UtmPoint> points, GeoReference geo) throws IOException {
        List<UtmPoint> distinct = withoutRepeats(points);
        if (distinct.isEmpty()) {
            return;
        }
        json.writeStartObject();
        json.writeStringField("type", "Feature");
        json.writeObjectFieldStart("geometry");
        if (distinct.size() == 1) {
            json.writeStringField("type", "Point");
            json.writeFieldName("coordinates");
            position(json, distinct.get(0), geo);
        } else {
            json.writeStringField("type", "LineString");
            json.writeArrayFieldStart("coordinates");
            for (UtmPoint p : distinct) {
                position(json, p, geo);
            }
            json.writeEndArray();
        }
        json.writeEndObject();
        json.writeObjectFieldStart("properties");
        json.writeNumberField("uav", track.id());
        json.writeStringField("label", track.label());
        json.writeStringField("kind", kind);
        json.writeFieldName("plannedSpeed");
        json.writeNumber(Decimals.trimmed(track.plannedSpeed(), 3));
        json.writeEndObject();
        json.writeEndObject();
    }

    private static void marker(JsonGenerator json, Marker m, GeoReference geo)
            throws IOException {
        json.writeStartObject();
        json.writeStringField("type", "Feature");
        json.writeObjectFieldStart("geometry");
        json.writeStringField("type", "Point");
        json.writeFieldName("coordinates");
        position(json, m.position(), geo);
        json.writeEndObject();
        json.writeObjectFieldStart("properties");
        json.writeStringField("kind", "marker");
        json.writeStringField("marker", m.kind().name());
        json.writeStringField("label", m.kind().label());
        json.writeFieldName("t");
        json.writeNumber(Decimals.trimmed(m.t(), 9));
        json.writeArrayFieldStart("uavs");
        for (long id : m.uavs()) {
            json.writeNumber(id);
        }
        json.writeEndArray();
        json.writeStringField("note", m.note());
        json.writeEndObject();
        json.writeEndObject();
    }

    private static void position(JsonGenerator json, UtmPoint p, GeoReference geo)
            throws IOException {
        GeoPoint g = geo.toGeo(p);
        json.writeStartArray();
        json.writeNumber(Decimals.trimmed(g.longitudeDeg(), 8));
        json.writeNumber(Decimals.trimmed(g.latitudeDeg(), 8));
        json.writeNumber(Decimals.trimmed(g.altitude(), 3));
        json.writeEndArray();
    }

    private static List<UtmPoint> withoutRepeats(List<UtmPoint> points) {
        List<UtmPoint> out = new ArrayList<>(points.size());
        for (UtmPoint p : points) {
            if (out.isEmpty() || !out.get(out.size() - 1).equals(p)) {
                out.add(p);
            }
        }
        return out;
    }
}
