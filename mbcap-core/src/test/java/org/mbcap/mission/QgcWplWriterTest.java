package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.StringReader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.geo.GeoPoint;

class QgcWplWriterTest {

    private static final MissionItem TAKEOFF = MissionItem.of(MissionCommand.TAKEOFF,
            MissionFrame.GLOBAL_RELATIVE_ALT, new GeoPoint(39.482594, -0.346265, 20));
    private static final MissionItem WAYPOINT = new MissionItem(MissionCommand.WAYPOINT,
            MissionFrame.GLOBAL, new GeoPoint(39.48283, -0.34645, 22.5), 2, 0.5, 0, -0.0, true);
    private static final MissionItem LAND = new MissionItem(MissionCommand.LAND,
            MissionFrame.GLOBAL_RELATIVE_ALT, new GeoPoint(0, 0, 0), 0, 0, 0, 0, false);

    @Test
    void writesTabSeparatedLinesWithHomeAsSeqZeroAndCurrent() {
        Mission mission = new Mission(Optional.of(new GeoPoint(39.482594, -0.346265, 0)),
                List.of(TAKEOFF, WAYPOINT, LAND), Optional.empty());

        assertThat(QgcWplWriter.toText(mission)).isEqualTo("""
                QGC WPL 110
                0\t1\t0\t16\t0\t0\t0\t0\t39.482594\t-0.346265\t0\t1
                1\t0\t3\t22\t0\t0\t0\t0\t39.482594\t-0.346265\t20\t1
                2\t0\t0\t16\t2\t0.5\t0\t-0\t39.48283\t-0.34645\t22.5\t1
                3\t0\t3\t21\t0\t0\t0\t0\t0\t0\t0\t0
                """);
    }

    @Test
    void missionWithoutHomeGetsTheFirstItemPositionAtAltitudeZero() throws Exception {
        Mission read = roundTrip(new Mission(List.of(TAKEOFF, WAYPOINT)));
        assertThat(read.home()).contains(new GeoPoint(39.482594, -0.346265, 0));
        assertThat(read.items()).containsExactly(TAKEOFF, WAYPOINT);
    }

    @Test
    void writtenMissionReadsBackEqualWithAwkwardNumbers() throws Exception {
        MissionItem odd = new MissionItem(MissionCommand.SPLINE_WAYPOINT,
                MissionFrame.GLOBAL_TERRAIN_ALT, new GeoPoint(-89.99999999999999,
                        179.99999999999997, 1.0E-7), 1.0 / 3, 1.0E15 + 0.5, -7, 359.9, false);
        Mission mission = new Mission(Optional.of(new GeoPoint(-0.0, 1.0E-10, -3.25)),
                List.of(TAKEOFF, odd, WAYPOINT, LAND), Optional.empty());
        assertThat(roundTrip(mission)).isEqualTo(mission);
    }

    @Test
    void sampleFileSurvivesReadWriteRead() throws Exception {
        Mission sample = QgcWplReader.read(QgcWplReaderTest.resource("quad.waypoints"));
        assertThat(roundTrip(sample)).isEqualTo(sample);
    }

    @Test
    void writesAFileThatReadsBack(@TempDir Path dir) throws Exception {
        Mission mission = new Mission(Optional.of(new GeoPoint(39.48, -0.34, 0)),
                List.of(TAKEOFF, WAYPOINT), Optional.empty());
        Path file = dir.resolve("out.waypoints");
        QgcWplWriter.write(mission, file);
        assertThat(Files.readString(file)).startsWith("QGC WPL 110\n0\t1\t");
        assertThat(QgcWplReader.read(file)).isEqualTo(mission);
    }

    private static Mission roundTrip(Mission mission) throws MissionFormatException {
        return QgcWplReader.read("round-trip.waypoints",
                new StringReader(QgcWplWriter.toText(mission)));
    }
}
