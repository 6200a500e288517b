package org.mbcap.sim.export;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.zip.ZipEntry;
import java.util.zip.ZipInputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.w3c.dom.Document;
import org.w3c.dom.Element;

class KmzWriterTest {

    private static final String KML = KmzWriter.KML_NAMESPACE;

    @TempDir
    Path dir;

    @Test
    void holdsOneDocKmlWithAPlacemarkPerPathAndMarker() throws IOException {
        SyntheticRuns.Run run = SyntheticRuns.faceToFace();
        Path file = dir.resolve("test_path_Google_Earth.kmz");

        KmzWriter.write("face to face", run.tracks(), run.markers(), SyntheticRuns.GEO, file);

        Document kml = Dom.parse(new ByteArrayInputStream(onlyEntry(Files.readAllBytes(file))));
        assertThat(kml.getDocumentElement().getNamespaceURI()).isEqualTo(KML);
        assertThat(Dom.elements(kml, KML, "Placemark")).hasSize(2 + 2 + run.markers().size());
        assertThat(Dom.elements(kml, KML, "Folder")).extracting(f -> firstText(f, "name"))
                .containsExactly("Flown paths", "Planned paths", "Events");
        Element flown = Dom.elements(kml, KML, "Folder").get(0);
        assertThat(flown.getElementsByTagNameNS(KML, "Placemark").getLength()).isEqualTo(2);
        assertThat(firstText(flown, "name")).isEqualTo("Flown paths");
        Element uav1 = (Element) flown.getElementsByTagNameNS(KML, "Placemark").item(0);
        assertThat(firstText(uav1, "name")).isEqualTo("UAV 1");
        assertThat(firstText(uav1, "styleUrl")).isEqualTo("#flown-0");
        assertThat(firstText(uav1, "altitudeMode")).isEqualTo("absolute");
    }

    @Test
    void coordinatesAreLonLatAbsoluteAltitudeAndProjectBack() throws IOException {
        SyntheticRuns.Run run = SyntheticRuns.faceToFace();
        Document kml = kml(run);

        List<double[]> all = new ArrayList<>();
        for (Element c : Dom.elements(kml, KML, "coordinates")) {
            for (String tuple : c.getTextContent().trim().split("\\s+")) {
                String[] v = tuple.split(",");
                all.add(new double[] {Double.parseDouble(v[0]), Double.parseDouble(v[1]),
                    Double.parseDouble(v[2])});
            }
        }
        assertThat(all).allSatisfy(c -> {
            assertThat(c[0]).isBetween(-0.36, -0.33);
            assertThat(c[1]).isBetween(39.47, 39.49);
        });
        double[] first = all.get(0);
        UtmPoint back = SyntheticRuns.GEO.projection().toUtm(
                new GeoPoint(first[1], first[0], first[2]));
        UtmPoint start = run.tracks().get(0).flown().get(0).position();
        assertThat(back.distance2d(start)).isLessThan(0.01);
        assertThat(first[2]).isCloseTo(start.z() + 20.0, within(1e-3));
    }

    @Test
    void stylesCycleTheReferenceColoursWithWidthFourAndOne() throws IOException {
        Document kml = kml(SyntheticRuns.faceToFace());

        Element flown0 = style(kml, "flown-0");
        Element flown1 = style(kml, "flown-1");
        Element planned0 = style(kml, "planned-0");
        assertThat(firstText(flown0, "color")).isEqualTo("ff000000");
        assertThat(firstText(flown1, "color")).isEqualTo("ffff0000");
        assertThat(firstText(flown0, "width")).isEqualTo("4");
        assertThat(firstText(planned0, "width")).isEqualTo("1");
        assertThat(KmzWriter.COLOURS).hasSize(9);
    }

    @Test
    void missionsAreDashedOnTheGround() throws IOException {
        Document kml = kml(SyntheticRuns.faceToFace());

        Element planned = Dom.elements(kml, KML, "Folder").get(1);
        Element mission = (Element) planned.getElementsByTagNameNS(KML, "Placemark").item(0);
        int dashes = mission.getElementsByTagNameNS(KML, "LineString").getLength();
        assertThat(dashes).isBetween(20, KmzWriter.MAX_DASHES);
        assertThat(firstText(mission, "altitudeMode")).isEqualTo("clampToGround");
    }

    @Test
    void convertsColoursToKmlByteOrder() {
        assertThat(KmzWriter.kmlColour("#0072B2")).isEqualTo("ffb27200");
    }

    private static Document kml(SyntheticRuns.Run run) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        KmzWriter.write("run", run.tracks(), run.markers(), SyntheticRuns.GEO, out);
        return Dom.parse(new ByteArrayInputStream(onlyEntry(out.toByteArray())));
    }

    private static byte[] onlyEntry(byte[] zip) throws IOException {
        try (ZipInputStream in = new ZipInputStream(new ByteArrayInputStream(zip))) {
            ZipEntry entry = in.getNextEntry();
            assertThat(entry).isNotNull();
            assertThat(entry.getName()).isEqualTo("doc.kml");
            byte[] kml = in.readAllBytes();
            assertThat(in.getNextEntry()).isNull();
            return kml;
        }
    }

    private static Element style(Document kml, String id) {
        for (Element s : Dom.elements(kml, KML, "Style")) {
            if (s.getAttribute("id").equals(id)) {
                return s;
            }
        }
        throw new AssertionError("no style " + id);
    }

    private static String firstText(Element e, String tag) {
        return e.getElementsByTagNameNS(KML, tag).item(0).getTextContent();
    }
}
