package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.io.ByteArrayInputStream;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.mbcap.geo.GeoPoint;
import org.mbcap.mission.KmlMissionOptions.MissionEnd;

class KmlMissionReaderTest {

    private static final String NAME = "test.kml";
    private static final MissionFrame RELATIVE = MissionFrame.GLOBAL_RELATIVE_ALT;

    @Test
    void readsEveryLineStringOfTheGoogleEarthSampleInDocumentOrder() throws Exception {
        List<Mission> missions = new KmlMissionReader()
                .read(QgcWplReaderTest.resource("mbcap.kml"));

        assertThat(missions).hasSize(2);
        assertThat(missions.get(0).home()).isEmpty();
        assertThat(missions.get(0).items()).containsExactly(
                MissionItem.of(MissionCommand.TAKEOFF, RELATIVE,
                        new GeoPoint(39.4823467, -0.3471219, 5)),
                waypoint(39.4838021, -0.3449125, 5, 0),
                waypoint(39.4852113, -0.3427317, 5, 0));
        // The sample has no altitudeMode: KML's clampToGround, so its 25 m is ignored.
        assertThat(missions.get(1).items()).containsExactly(
                MissionItem.of(MissionCommand.TAKEOFF, RELATIVE,
                        new GeoPoint(39.4822517, -0.3428102, 5)),
                waypoint(39.4837456, -0.3448830, 5, 0),
                waypoint(39.4853390, -0.3470025, 5, 0));
        assertThat(missions.get(1).warnings()).singleElement().asString()
                .startsWith(QgcWplReaderTest.resource("mbcap.kml") + ":40: altitudeMode"
                        + " clampToGround (the KML default): the path lies on the ground and its"
                        + " altitudes are ignored; it is flown at 5 m above home");
    }

    @Test
    void relativeToGroundFliesTheAltitudesAboveHomeRaisingLowOnes() throws Exception {
        Mission mission = new KmlMissionReader().readSingle(NAME, new StringReader(
                kml("1,2,10 3,4,2 5,6,30", "relativeToGround")));
        assertThat(mission.home()).isEmpty();
        assertThat(mission.items()).extracting(item -> item.position().altitude())
                .containsExactly(10.0, 5.0, 30.0);
        assertThat(mission.items()).extracting(MissionItem::frame).containsOnly(RELATIVE);
        assertThat(mission.warnings()).containsExactly(NAME + ":3: altitudes below 5 m above"
                + " home are raised to it (the KML minimum altitude)");
    }

    /** QGroundControl's KML export: home on the ground first, then the path above sea level. */
    @Test
    void absoluteAltitudesAreAboveSeaLevelWithHomeTheFirstCoordinate() throws Exception {
        Mission mission = new KmlMissionReader().readSingle(NAME, new StringReader(
                kml("1,2,488 1,2,518 3,4,519 5,6,490", "absolute")));
        assertThat(mission.home()).contains(new GeoPoint(2, 1, 488));
        assertThat(mission.items()).containsExactly(
                MissionItem.of(MissionCommand.TAKEOFF, RELATIVE, new GeoPoint(2, 1, 30)),
                new MissionItem(MissionCommand.WAYPOINT, MissionFrame.GLOBAL,
                        new GeoPoint(2, 1, 518), 0, 0, 0, 0, true),
                new MissionItem(MissionCommand.WAYPOINT, MissionFrame.GLOBAL,
                        new GeoPoint(4, 3, 519), 0, 0, 0, 0, true),
                new MissionItem(MissionCommand.WAYPOINT, MissionFrame.GLOBAL,
                        new GeoPoint(6, 5, 493), 0, 0, 0, 0, true));
        assertThat(mission.warnings()).singleElement().asString().contains("home is the first"
                + " coordinate, on the ground at 488 m above sea level", "raised");
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', textBlock = """
            relativeToSeaFloor | altitudeMode relativeToSeaFloor measures from the sea floor
            onTheMoon | altitudeMode 'onTheMoon' is none of relativeToGround, clampToGround and\
             absolute
            """)
    void otherAltitudeModeIsRejectedAtItsElement(String mode, String reason) {
        String kml = "<kml>\n<Placemark>\n<LineString>\n<altitudeMode>" + mode
                + "</altitudeMode>\n<coordinates>1,2 3,4</coordinates>\n</LineString>\n"
                + "</Placemark>\n</kml>\n";
        checkRejected(kml, 4, reason);
    }

    @Test
    void readSingleRejectsTwoPathsAtTheSecondLineString() {
        MissionFormatException e = catchThrowableOfType(MissionFormatException.class,
                () -> new KmlMissionReader().readSingle(QgcWplReaderTest.resource("mbcap.kml")));
        assertThat(e.line()).isEqualTo(40);
        assertThat(e.reason()).isEqualTo("expected one <LineString> (one UAV), found 2");
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', textBlock = """
            <kml xmlns="http://www.opengis.net/kml/2.2"> | </kml> | ''
            <kml xmlns="http://earth.google.com/kml/2.1"> | </kml> | ''
            <kml xmlns="http://earth.google.com/kml/2.0"> | </kml> | ''
            <kml> | </kml> | ''
            <k:kml xmlns:k="http://www.opengis.net/kml/2.2"> | </k:kml> | k:
            """)
    void lineStringIsFoundWhateverTheNamespace(String open, String close, String prefix)
            throws Exception {
        String kml = open + "<" + prefix + "Placemark><" + prefix + "LineString><" + prefix
                + "altitudeMode>relativeToGround</" + prefix + "altitudeMode><" + prefix
                + "coordinates>1,2,10 3,4,20</" + prefix + "coordinates></" + prefix
                + "LineString></" + prefix + "Placemark>" + close;
        assertThat(new KmlMissionReader().readSingle(NAME, new StringReader(kml)).items())
                .containsExactly(
                        MissionItem.of(MissionCommand.TAKEOFF, RELATIVE, new GeoPoint(2, 1, 10)),
                        waypoint(4, 3, 20, 0));
    }

    @Test
    void optionsRaiseLowAltitudesSetTheDelayAndAppendTheEnd() throws Exception {
        KmlMissionOptions options = KmlMissionOptions.DEFAULTS.withMinimumAltitude(12)
                .withWaypointDelay(3).withMissionEnd(MissionEnd.LAND);
        Mission mission = new KmlMissionReader(options).readSingle(NAME,
                new StringReader(kml("1,2,-4 3,4,11.5 5,6,40", "relativeToGround")));
        assertThat(mission.items()).containsExactly(
                MissionItem.of(MissionCommand.TAKEOFF, RELATIVE, new GeoPoint(2, 1, 12)),
                waypoint(4, 3, 12, 3),
                waypoint(6, 5, 40, 3),
                new MissionItem(MissionCommand.LAND, RELATIVE, new GeoPoint(0, 0, 0),
                        0, 0, 0, 0, false));
    }

    @Test
    void rtlEndAppendsReturnToLaunchWithoutPosition() throws Exception {
        Mission mission = new KmlMissionReader(KmlMissionOptions.DEFAULTS
                .withMissionEnd(MissionEnd.RTL)).readSingle(NAME, new StringReader(kml("1,2 3,4")));
        assertThat(mission.items()).last().isEqualTo(new MissionItem(
                MissionCommand.RETURN_TO_LAUNCH, RELATIVE, new GeoPoint(0, 0, 0), 0, 0, 0, 0,
                false));
        assertThat(mission.items()).hasSize(3);
    }

    @ParameterizedTest
    @ValueSource(strings = {"1,2 3,4", "\n\t1,2\n\t\t3,4\n", "  1,2\r\n3,4  ", "1,2,0\t3,4,0"})
    void tuplesAreSeparatedByAnyXmlWhitespaceAndAltitudeIsOptional(String coordinates)
            throws Exception {
        Mission mission = new KmlMissionReader().readSingle(NAME,
                new StringReader(kml(coordinates)));
        assertThat(mission.items()).extracting(MissionItem::position).containsExactly(
                new GeoPoint(2, 1, 5), new GeoPoint(4, 3, 5));
    }

    @Test
    void textSplitByCommentAndCdataStillParses() throws Exception {
        Mission mission = new KmlMissionReader().readSingle(NAME,
                new StringReader(kml("1,2,10 <!-- start --> <![CDATA[3,4,20]]> 5,6,30",
                        "relativeToGround")));
        assertThat(mission.items()).extracting(item -> item.position().altitude())
                .containsExactly(10.0, 20.0, 30.0);
    }

    @Test
    void utf8BytesWithDeclarationAreRead() throws Exception {
        byte[] bytes = ("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + kml("1,2 3,4"))
                .replace("<kml>", "<kml><name>Camí de València</name>")
                .getBytes(StandardCharsets.UTF_8);
        assertThat(new KmlMissionReader().read(NAME, new ByteArrayInputStream(bytes))).hasSize(1);
    }

    /**
     * Checks each rejection. The document puts {@code <LineString>} on line 3 and
     * {@code <coordinates>} on line 4; the coordinates text starts on line 4 too.
     */
    @ParameterizedTest(name = "{2}")
    @CsvSource(delimiter = '|', textBlock = """
            -0.34,39.48,0 | 4 | <coordinates> needs at least 2 longitude,latitude[,altitude]\
             tuples, found 1
            '' | 4 | found 0
            1,2\\n3,4\\n5,6,7,8 | 6 | coordinate '5,6,7,8' must be longitude,latitude[,altitude]
            1,2\\n3 | 5 | coordinate '3' must be
            -0.34, 39.48, 0 3,4 | 4 | coordinate '-0.34,' must be longitude,latitude[,altitude]\
             without spaces
            1,2\\n\\nwest,4 | 6 | longitude in coordinate 'west,4' must be a finite decimal number
            1,2 3,north | 4 | latitude in coordinate '3,north' must be a finite
            1,2 3,4,NaN | 4 | altitude in coordinate '3,4,NaN' must be a finite
            1,2 3,95 | 4 | latitude 95.0 is outside -90..90 deg
            1,2\\n181,4 | 5 | longitude 181.0 is outside -180..180 deg
            1,2 <!-- two lines\\n comment --> 3,4 \\n 5,6,x | 6 | altitude in coordinate '5,6,x'
            """)
    void badCoordinatesAreRejectedAtTheirLine(String coordinates, int line, String reason) {
        checkRejected(kml(coordinates.replace("\\n", "\n")), line, reason);
    }

    @ParameterizedTest(name = "{2}")
    @CsvSource(delimiter = '|', textBlock = """
            <kml>\\n<Placemark>\\n<LineString>\\n<tessellate>1</tessellate>\\n</LineString>\\n\
            </Placemark>\\n</kml> | 3 | <LineString> has no <coordinates>
            <kml>\\n<LineString><coordinates>1,2 3,4</coordinates>\\n<coordinates>1,2 3,4\
            </coordinates></LineString></kml> | 3 | <LineString> has more than one <coordinates>
            <kml>\\n<Placemark>\\n<Point><coordinates>1,2</coordinates></Point>\\n</Placemark>\
            \\n</kml>\\n | 5 | no <LineString> in the file
            <kml>\\n<Placemark>\\n<LineString>\\n</Placemark></kml> | 4 | not well-formed XML
            '' | 1 | not well-formed XML
            not xml at all | 1 | not well-formed XML
            <kml><LineString><coordinates>1,2 &bad; 3,4</coordinates></LineString></kml> | 1 | \
            not well-formed XML: The entity "bad" was referenced, but not declared.
            <kml>\\n<gx:LineString/></kml> | 2 | \
            not well-formed XML: the prefix of element gx:LineString is not bound to a namespace
            """)
    void badDocumentIsRejectedAtItsLine(String document, int line, String reason) {
        checkRejected(document.replace("\\n", "\n"), line, reason);
    }

    @Test
    void externalEntityIsNeverResolved(@TempDir Path dir) throws Exception {
        Path secret = dir.resolve("secret.txt");
        Files.writeString(secret, "1,2,10 3,4,20");
        String kml = "<?xml version=\"1.0\"?>\n"
                + "<!DOCTYPE kml [<!ENTITY path SYSTEM \"" + secret.toUri() + "\">]>\n"
                + "<kml><LineString><coordinates>&path;</coordinates></LineString></kml>\n";
        // If the entity were expanded, the file's coordinates would make a valid mission.
        checkRejected(kml, 3, "\"path\" was referenced, but not declared");
    }

    @Test
    void missingFileIsRejectedAtLineZero() {
        MissionFormatException e = catchThrowableOfType(MissionFormatException.class,
                () -> new KmlMissionReader().read(Path.of("missing.kml")));
        assertThat(e.getMessage()).isEqualTo("missing.kml:0: cannot read file: no such file");
    }

    private static MissionItem waypoint(double lat, double lon, double alt, double delay) {
        return new MissionItem(MissionCommand.WAYPOINT, RELATIVE, new GeoPoint(lat, lon, alt),
                delay, 0, 0, 0, true);
    }

    /** Returns a KML document with the LineString on line 3 and coordinates on line 4. */
    private static String kml(String coordinates) {
        return "<kml>\n<Placemark>\n<LineString>\n<coordinates>" + coordinates
                + "</coordinates>\n</LineString>\n</Placemark>\n</kml>\n";
    }

    /** Returns the KML document of {@link #kml(String)} with the path's altitudeMode. */
    private static String kml(String coordinates, String altitudeMode) {
        return kml(coordinates).replace("<coordinates>", "<altitudeMode>" + altitudeMode
                + "</altitudeMode><coordinates>");
    }

    private static void checkRejected(String kml, int line, String reason) {
        MissionFormatException e = catchThrowableOfType(MissionFormatException.class,
                () -> new KmlMissionReader().read(NAME, new StringReader(kml)));
        assertThat(e).as("rejection of%n%s", kml).isNotNull();
        assertThat(e.reason()).contains(reason);
        assertThat(e.line()).as(e.getMessage()).isEqualTo(line);
        assertThat(e.file()).isEqualTo(Path.of(NAME));
    }
}
