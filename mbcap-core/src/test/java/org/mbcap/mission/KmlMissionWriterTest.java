package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.StringReader;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.geo.GeoPoint;
import org.mbcap.mission.KmlMissionOptions.MissionEnd;

class KmlMissionWriterTest {

    private static final MissionFrame RELATIVE = MissionFrame.GLOBAL_RELATIVE_ALT;
    private static final Mission FIRST = new Mission(List.of(
            MissionItem.of(MissionCommand.TAKEOFF, RELATIVE, new GeoPoint(39.48, -0.34, 20)),
            waypoint(39.49, -0.35, 22.5)));
    private static final Mission SECOND = new Mission(List.of(
            MissionItem.of(MissionCommand.TAKEOFF, RELATIVE, new GeoPoint(-33.5, 151.25, 10)),
            waypoint(-33.4999999, 151.2500001, 30),
            waypoint(-33.49, 151.26, 30),
            new MissionItem(MissionCommand.LAND, RELATIVE, new GeoPoint(0, 0, 0), 0, 0, 0, 0,
                    false)));

    @Test
    void writesOnePlacemarkPerMissionWithRelativeAltitudes() {
        assertThat(KmlMissionWriter.toText(List.of(FIRST))).isEqualTo("""
                <?xml version="1.0" encoding="UTF-8"?>
                <kml xmlns="http://www.opengis.net/kml/2.2">
                  <Document>
                    <name>mbcap missions</name>
                    <Placemark>
                      <name>UAV 0</name>
                      <LineString>
                        <altitudeMode>relativeToGround</altitudeMode>
                        <coordinates>
                          -0.34,39.48,20
                          -0.35,39.49,22.5
                        </coordinates>
                      </LineString>
                    </Placemark>
                  </Document>
                </kml>
                """);
    }

    @Test
    void writtenMissionsReadBackInOrder() throws Exception {
        String text = KmlMissionWriter.toText(List.of(FIRST, FIRST));
        assertThat(new KmlMissionReader().read("out.kml", new StringReader(text)))
                .containsExactly(FIRST, FIRST);
        assertThat(text).contains("<name>UAV 1</name>");
    }

    @Test
    void landEndIsLeftToTheReaderOptions() throws Exception {
        String text = KmlMissionWriter.toText(List.of(SECOND));
        assertThat(text).doesNotContain("0,0,0");
        KmlMissionReader landing = new KmlMissionReader(
                KmlMissionOptions.DEFAULTS.withMissionEnd(MissionEnd.LAND));
        assertThat(landing.readSingle("out.kml", new StringReader(text))).isEqualTo(SECOND);
    }

    @Test
    void writesAFileThatReadsBack(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("missions.kml");
        KmlMissionWriter.write(List.of(FIRST), file);
        assertThat(new KmlMissionReader().readSingle(file)).isEqualTo(FIRST);
    }

    @Test
    void homeIsNotWrittenBecauseKmlHasNone() throws Exception {
        Mission withHome = new Mission(Optional.of(new GeoPoint(1, 2, 3)), FIRST.items(),
                Optional.of(5.0));
        String text = KmlMissionWriter.toText(List.of(withHome));
        assertThat(new KmlMissionReader().readSingle("out.kml", new StringReader(text)))
                .isEqualTo(FIRST);
    }

    @Test
    void noMissionIsRefused() {
        assertThatThrownBy(() -> KmlMissionWriter.toText(List.of()))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("no mission");
    }

    @Test
    void missionWithOnePositionIsRefusedBecauseItCannotBeReadBack() {
        Mission takeoffAndLand = new Mission(List.of(
                MissionItem.of(MissionCommand.TAKEOFF, RELATIVE, new GeoPoint(1, 2, 10)),
                MissionItem.of(MissionCommand.LAND, RELATIVE, new GeoPoint(0, 0, 0))));
        assertThatThrownBy(() -> KmlMissionWriter.toText(List.of(FIRST, takeoffAndLand)))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessage("mission 1 has 1 positions; a KML path needs at least 2");
    }

    private static MissionItem waypoint(double lat, double lon, double alt) {
        return MissionItem.of(MissionCommand.WAYPOINT, RELATIVE, new GeoPoint(lat, lon, alt));
    }
}
