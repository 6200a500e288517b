package org.mbcap.sim.export;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.StringWriter;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;

class GeoJsonWriterTest {

    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    @Test
    void writesAFeatureCollectionOfFlownPlannedAndMarkerFeatures() throws IOException {
        SyntheticRuns.Run run = SyntheticRuns.faceToFace();
        Path file = dir.resolve("run.geojson");

        GeoJsonWriter.write(run.tracks(), run.markers(), SyntheticRuns.GEO, file);

        JsonNode root = JSON.readTree(file.toFile());
        assertThat(root.get("type").asText()).isEqualTo("FeatureCollection");
        JsonNode features = root.get("features");
        assertThat(features).hasSize(2 + 2 + run.markers().size());
        assertThat(features.get(0).at("/properties/kind").asText()).isEqualTo("flown");
        assertThat(features.get(0).at("/properties/uav").asLong()).isEqualTo(1);
        assertThat(features.get(0).at("/properties/plannedSpeed").asDouble()).isEqualTo(10.0);
        assertThat(features.get(2).at("/properties/kind").asText()).isEqualTo("planned");
        assertThat(features.get(2).at("/geometry/type").asText()).isEqualTo("LineString");
        JsonNode marker = features.get(4);
        assertThat(marker.at("/geometry/type").asText()).isEqualTo("Point");
        assertThat(marker.at("/properties/marker").asText()).isEqualTo("RISK");
        assertThat(marker.at("/properties/uavs")).hasSize(2);
    }

    @Test
    void positionsAreLongitudeLatitudeAltitude() throws IOException {
        SyntheticRuns.Run run = SyntheticRuns.faceToFace();
        JsonNode features = geoJson(run.tracks(), run.markers()).get("features");

        JsonNode first = features.get(0).at("/geometry/coordinates").get(0);
        UtmPoint start = run.tracks().get(0).flown().get(0).position();
        GeoPoint expected = SyntheticRuns.GEO.toGeo(start);
        assertThat(first).hasSize(3);
        assertThat(first.get(0).asDouble()).isCloseTo(expected.longitudeDeg(), within(1e-7));
        assertThat(first.get(1).asDouble()).isCloseTo(expected.latitudeDeg(), within(1e-7));
        assertThat(first.get(2).asDouble()).isCloseTo(start.z() + 20.0, within(1e-3));
        assertThat(first.get(0).asDouble()).isNegative();
    }

    @Test
    void dropsRepeatedPositionsAndTurnsASinglePositionIntoAPoint() throws IOException {
        UtmPoint p = SyntheticRuns.at(0, 0, 10);
        UtmPoint q = SyntheticRuns.at(5, 0, 10);
        UavTrack moving = new UavTrack(1, "UAV 1", 5, List.of(p, q), List.of(
                new TrackPoint(0, p, 0, 0, 0), new TrackPoint(1, p, 0, 0, 0),
                new TrackPoint(2, q, 0, 0, 0)), List.of());
        UavTrack parked = new UavTrack(2, "UAV 2", 5, List.of(), List.of(
                new TrackPoint(0, q, 0, 0, 0), new TrackPoint(1, q, 0, 0, 0)), List.of());

        JsonNode features = geoJson(List.of(moving, parked), List.of()).get("features");

        assertThat(features).hasSize(3);
        assertThat(features.get(0).at("/geometry/coordinates")).hasSize(2);
        assertThat(features.get(1).at("/geometry/type").asText()).isEqualTo("Point");
        assertThat(features.get(2).at("/properties/kind").asText()).isEqualTo("planned");
    }

    private static JsonNode geoJson(List<UavTrack> tracks, List<Marker> markers)
            throws IOException {
        StringWriter out = new StringWriter();
        GeoJsonWriter.write(tracks, markers, SyntheticRuns.GEO, out);
        return JSON.readTree(out.toString());
    }
}
