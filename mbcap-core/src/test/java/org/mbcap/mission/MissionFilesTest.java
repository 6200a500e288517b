package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.io.StringReader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.mbcap.mission.KmlMissionOptions.MissionEnd;

class MissionFilesTest {

    @TempDir
    private Path dir;

    @ParameterizedTest
    @CsvSource({"quad.waypoints, mission.waypoints", "quad.waypoints, MISSION.TXT",
        "survey-area.plan, mission.plan", "survey-area.plan, Mission.Plan"})
    void extensionPicksTheReaderWhateverItsCase(String sample, String copyName)
            throws Exception {
        Path copy = Files.copy(QgcWplReaderTest.resource(sample), dir.resolve(copyName));
        Mission expected = sample.endsWith(".plan")
                ? QgcPlanReader.read(QgcWplReaderTest.resource(sample))
                : QgcWplReader.read(QgcWplReaderTest.resource(sample));
        assertThat(MissionFiles.read(copy)).isEqualTo(expected);
    }

    @Test
    void kmlFileIsReadAsOneMissionWithTheGivenOptions() throws Exception {
        Path kml = dir.resolve("uav.kml");
        Mission written = new KmlMissionReader().readSingle("in.kml", new StringReader(
                "<kml><LineString><altitudeMode>relativeToGround</altitudeMode>"
                        + "<coordinates>1,2,10 3,4,20</coordinates></LineString></kml>"));
        KmlMissionWriter.write(List.of(written), kml);

        assertThat(MissionFiles.read(kml).items()).isEqualTo(written.items());
        assertThat(MissionFiles.read(kml, KmlMissionOptions.DEFAULTS
                .withMissionEnd(MissionEnd.RTL)).items()).last()
                .extracting(MissionItem::command).isEqualTo(MissionCommand.RETURN_TO_LAUNCH);
    }

    @Test
    void kmlWithTwoPathsIsRejectedBecauseOneFileIsOneMission() throws Exception {
        Path copy = Files.copy(QgcWplReaderTest.resource("mbcap.kml"), dir.resolve("two.kml"));
        MissionFormatException e = catchThrowableOfType(MissionFormatException.class,
                () -> MissionFiles.read(copy));
        assertThat(e.line()).isEqualTo(40);
    }

    @ParameterizedTest
    @ValueSource(strings = {"mission.json", "mission.kmx", "mission", "waypoints"})
    void otherExtensionIsRejectedListingTheAcceptedOnes(String name) {
        MissionFormatException e = catchThrowableOfType(MissionFormatException.class,
                () -> MissionFiles.read(dir.resolve(name)));
        assertThat(e.line()).isZero();
        assertThat(e.reason()).contains(".waypoints", ".txt", ".plan", ".kml", ".kmz");
    }

    @Test
    void kmzIsReadFromItsDocKml() throws Exception {
        Path kmz = dir.resolve("path.kmz");
        try (var zip = new java.util.zip.ZipOutputStream(Files.newOutputStream(kmz))) {
            zip.putNextEntry(new java.util.zip.ZipEntry("files/icon.png"));
            zip.write(new byte[] {1, 2, 3});
            zip.putNextEntry(new java.util.zip.ZipEntry("doc.kml"));
            zip.write(("<kml><LineString><altitudeMode>relativeToGround</altitudeMode>"
                    + "<coordinates>1,2,10 3,4,20</coordinates></LineString></kml>")
                    .getBytes(java.nio.charset.StandardCharsets.UTF_8));
        }
        Mission mission = MissionFiles.read(kmz);
        assertThat(mission.items()).extracting(item -> item.position().altitude())
                .containsExactly(10.0, 20.0);
    }

    @Test
    void kmzWithoutKmlOrNotZipIsRejectedAtLineZero() throws Exception {
        Path notZip = Files.writeString(dir.resolve("text.kmz"), "<kml/>");
        MissionFormatException e = catchThrowableOfType(MissionFormatException.class,
                () -> MissionFiles.read(notZip));
        assertThat(e.getMessage()).isEqualTo(notZip + ":0: the KMZ holds no .kml file");
        Path badKml = dir.resolve("bad.kmz");
        try (var zip = new java.util.zip.ZipOutputStream(Files.newOutputStream(badKml))) {
            zip.putNextEntry(new java.util.zip.ZipEntry("doc.kml"));
            zip.write("<kml>\n<LineString>".getBytes(java.nio.charset.StandardCharsets.UTF_8));
        }
        e = catchThrowableOfType(MissionFormatException.class, () -> MissionFiles.read(badKml));
        assertThat(e.getMessage()).startsWith(badKml + "!/doc.kml:2: not well-formed XML");
    }

    @ParameterizedTest
    @ValueSource(strings = {"gone.waypoints", "gone.txt", "gone.plan", "gone.kml"})
    void missingFileIsRejectedAtLineZeroWithTheIoReason(String name) {
        Path missing = dir.resolve(name);
        MissionFormatException e = catchThrowableOfType(MissionFormatException.class,
                () -> MissionFiles.read(missing));
        assertThat(e.getMessage()).isEqualTo(missing + ":0: cannot read file: no such file");
    }

    @Test
    void directoryIsRejectedAsUnreadable() throws Exception {
        Path directory = Files.createDirectory(dir.resolve("folder.plan"));
        MissionFormatException e = catchThrowableOfType(MissionFormatException.class,
                () -> MissionFiles.read(directory));
        assertThat(e.line()).isZero();
        assertThat(e.reason()).startsWith("cannot read file: ");
    }
}
