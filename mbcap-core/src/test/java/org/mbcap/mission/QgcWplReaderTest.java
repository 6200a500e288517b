package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.io.IOException;
import java.io.InputStream;
import java.io.Reader;
import java.io.StringReader;
import java.net.URISyntaxException;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.mbcap.geo.GeoPoint;

class QgcWplReaderTest {

    private static final String NAME = "test.waypoints";
    private static final String HOME = "0 1 0 16 0 0 0 0 39.48 -0.34 0 1";
    private static final String TAKEOFF = "1 0 3 22 0 0 0 0 39.48 -0.34 20 1";
    private static final String WAYPOINT = "2 0 0 16 0 0 0 0 39.49 -0.35 25 1";

    @Test
    void readsTheArduSimShapedSampleEndingWithLand() throws Exception {
        Mission mission = QgcWplReader.read(resource("quad.waypoints"));

        assertThat(mission.home()).contains(new GeoPoint(39.482594, -0.346265, 0));
        assertThat(mission.plannedSpeed()).isEmpty();
        assertThat(mission.items()).hasSize(7);
        assertThat(mission.items().get(0)).isEqualTo(MissionItem.of(MissionCommand.TAKEOFF,
                MissionFrame.GLOBAL_RELATIVE_ALT, new GeoPoint(39.482594, -0.346265, 20)));
        assertThat(mission.items().get(3)).isEqualTo(new MissionItem(MissionCommand.WAYPOINT,
                MissionFrame.GLOBAL, new GeoPoint(39.484106, -0.344380, 25), 2, 0, 0, 0, true));
        assertThat(mission.items().get(4).command()).isEqualTo(MissionCommand.SPLINE_WAYPOINT);
        MissionItem last = mission.items().get(6);
        assertThat(last.command()).isEqualTo(MissionCommand.LAND);
        assertThat(last.hasCoordinates()).isFalse();
    }

    @Test
    void embeddedResourceIsReadAsUtf8FromAStream() throws Exception {
        try (InputStream in = getClass().getResourceAsStream("/missions/quad.waypoints")) {
            assertThat(QgcWplReader.read("quad.waypoints", in))
                    .isEqualTo(QgcWplReader.read(resource("quad.waypoints")));
        }
    }

    @ParameterizedTest
    @ValueSource(strings = {"QGC WPL 110", "qgc wpl 110", "  QGC WPL 110\t", "\uFEFFQGC WPL 110"})
    void headerIsTrimmedAndCaseInsensitive(String header) throws Exception {
        Mission mission = read(header + "\n" + dataLines(HOME, TAKEOFF, WAYPOINT));
        assertThat(mission.items()).hasSize(2);
    }

    @Test
    void runsOfSpacesAndCrLfLineEndsAreAccepted() throws Exception {
        String text = "QGC WPL 110\r\n" + HOME.replace(" ", "   ") + "\r\n"
                + TAKEOFF.replace(" ", " \t ") + "\r\n" + WAYPOINT + "\r\n";
        assertThat(read(text)).isEqualTo(read(tabs(HOME, TAKEOFF, WAYPOINT)));
    }

    @Test
    void blankLinesAreSkippedButStillCounted() throws Exception {
        String text = tabs(HOME, "", TAKEOFF, "  ", WAYPOINT, "3 0 0 177 0 0 0 0 0 0 0 1", "");
        MissionFormatException e = rejected(text);
        assertThat(e.line()).isEqualTo(7);
    }

    @ParameterizedTest
    @CsvSource(delimiter = ';', textBlock = """
            3 0 0 20 0 0 0 0 0 0 0 0               ; RETURN_TO_LAUNCH
            3 0 3 21 0 0 0 0 0 0 0 1               ; LAND
            3 0 2 21 0 0 0 0 0 0 0 1               ; LAND
            3 0 0 82 0 0 0 0 39.5 -0.36 30 1       ; SPLINE_WAYPOINT
            3 0 10 16 0 0 0 0 39.5 -0.36 30 1      ; WAYPOINT
            """)
    void lastItemMayAlsoBeLandOrReturnToLaunch(String lastLine, MissionCommand expected)
            throws Exception {
        Mission mission = read(tabs(HOME, TAKEOFF, WAYPOINT, lastLine));
        assertThat(mission.items()).hasSize(3);
        assertThat(mission.items().get(2).command()).isEqualTo(expected);
    }

    @Test
    void homeCommandAndFrameAreNotChecked() throws Exception {
        Mission mission = read(tabs("0 0 3 22 0 0 0 0 39.48 -0.34 12.5 0", TAKEOFF, WAYPOINT));
        assertThat(mission.home()).contains(new GeoPoint(39.48, -0.34, 12.5));
    }

    /**
     * Checks each rejection. {@code |} separates data lines, H, T and W stand for a good home,
     * take-off and waypoint line; the header is line 1, so the first data line is line 2.
     */
    @ParameterizedTest(name = "line {1}: {2}")
    @CsvSource(delimiter = ';', textBlock = """
            H|T|W|3 0 0 177 2 1 0 0 0 0 0 1|4 0 0 16 0 0 0 0 1 1 1 1 ; 5 ; command 177
            H|T|W|3 0 0 179 0 5 -1 0 0 0 0 1 ; 5 ; command 179 is not supported: DO_SET_HOME
            H|T|W|3 0 0 21 0 0 0 0 0 0 0 1|4 0 0 16 0 0 0 0 1 1 1 1 ; 5 ; 21 (LAND) is allowed only
            H|T|W|3 0 0 20 0 0 0 0 0 0 0 1|4 0 0 16 0 0 0 0 1 1 1 1 ; 5 ; 20 (RETURN_TO_LAUNCH) is
            H|T|W|3 0 3 22 0 0 0 0 39.5 -0.3 10 1 ; 5 ; 22 (TAKEOFF) is allowed only as the first
            H ; 2 ; mission has no items
            H|T ; 3 ; mission needs at least one waypoint after the take-off
            H|1 0 3 16 0 0 0 0 39.48 -0.34 20 1|W ; 3 ; take-off (command 22), found command 16
            H|1 0 0 22 0 0 0 0 39.48 -0.34 20 1|W ; 3 ; take-off must use frame 3
            H|1 0 3 22 0 0 0 0 39.48 -0.34 0 1|W ; 3 ; take-off altitude must be > 0 m, found 0.0
            H|1 0 3 22 0 0 0 0 39.48 -0.34 -5 1|W ; 3 ; take-off altitude must be > 0 m, found -5.0
            H|T|3 0 0 16 0 0 0 0 39.49 -0.35 25 1 ; 4 ; seq 3 is out of order; expected seq 2
            1 0 0 16 0 0 0 0 39.49 -0.35 25 1|T|W ; 2 ; seq 1 is out of order; expected seq 0
            H|T|2 0 0 16 0 0 0 0 39.49 -0.35 25 ; 4 ; expected 12 fields
            H|T|2 0 0 16 0 0 0 0 39.49 -0.35 25 1 1 ; 4 ; found 13
            H|T|2 0 0 16 0 0 0 0 north -0.35 25 1 ; 4 ; latitude (param5) must be a finite decimal
            H|T|2 0 0 16 NaN 0 0 0 39.49 -0.35 25 1 ; 4 ; param1 must be a finite decimal
            H|T|2 0 0 16 0 0 0 0 39.49 -0.35 Infinity 1 ; 4 ; altitude (param7) must be a finite
            H|T|2 0 0 16 0 0 0 0 39.49 -0.35 1e999 1 ; 4 ; altitude (param7) must be a finite
            H|T|2 0 0 16 0 0 0 0 91 -0.35 25 1 ; 4 ; latitude 91.0 is outside -90..90
            H|T|2 0 0 16 0 0 0 0 39.49 -181 25 1 ; 4 ; longitude -181.0 is outside -180..180
            0 1 0 16 0 0 0 0 -90.5 0 0 1|T|W ; 2 ; latitude -90.5 is outside
            H|T|2 0 1 16 0 0 0 0 39.49 -0.35 25 1 ; 4 ; frame 1 is not supported
            H|T|2 0 3.0 16 0 0 0 0 39.49 -0.35 25 1 ; 4 ; frame must be an integer, found '3.0'
            H|T|2 0 0 16 0 0 0 0 39.49 -0.35 25 2 ; 4 ; autocontinue must be 0 or 1, found 2
            H|T|2 x 0 16 0 0 0 0 39.49 -0.35 25 1 ; 4 ; current must be an integer
            zero 1 0 16 0 0 0 0 39.48 -0.34 0 1|T|W ; 2 ; seq must be an integer, found 'zero'
            H|T|2 0 0 99999999999 0 0 0 0 39.49 -0.35 25 1 ; 4 ; command must be an integer
            """)
    void ruleBreakIsRejectedAtItsLine(String dataLines, int line, String reason) {
        String[] lines = Arrays.stream(dataLines.split("\\|"))
                .map(QgcWplReaderTest::expand)
                .toArray(String[]::new);
        MissionFormatException e = rejected(tabs(lines));
        assertThat(e.line()).isEqualTo(line);
        assertThat(e.reason()).contains(reason);
        assertThat(e.getMessage()).isEqualTo(NAME + ":" + line + ": " + e.reason());
    }

    @ParameterizedTest
    @CsvSource(delimiter = ';', textBlock = """
            QGC WPL 120     ; found 'QGC WPL 120'
            QGC WPL 110 x   ; found 'QGC WPL 110 x'
            0 1 0 16 0 0 0 0 39.48 -0.34 0 1 ; the first line must be 'QGC WPL 110'
            """)
    void wrongFirstLineIsRejectedAtLineOne(String firstLine, String reason) {
        MissionFormatException e = rejected(firstLine + "\n" + HOME + "\n");
        assertThat(e.line()).isEqualTo(1);
        assertThat(e.reason()).contains(reason);
    }

    @Test
    void emptyInputIsRejectedAtLineOne() {
        MissionFormatException e = rejected("");
        assertThat(e.line()).isEqualTo(1);
        assertThat(e.reason()).contains("file is empty");
    }

    @Test
    void headerWithoutHomeIsRejected() {
        MissionFormatException e = rejected("QGC WPL 110\n\n");
        assertThat(e.line()).isEqualTo(2);
        assertThat(e.reason()).contains("no home line");
    }

    @Test
    void missingFileIsRejectedAtLineZero() {
        Path missing = Path.of("no/such/dir/quad.waypoints");
        MissionFormatException e = catchThrowableOfType(MissionFormatException.class,
                () -> QgcWplReader.read(missing));
        assertThat(e.getMessage()).isEqualTo(missing + ":0: cannot read file: no such file");
    }

    @Test
    void failingReaderIsReportedAsUnreadable() {
        Reader broken = new Reader() {
            @Override
            public int read(char[] buffer, int offset, int length) throws IOException {
                throw new IOException("device gone");
            }

            @Override
            public void close() {
                // Nothing to close.
            }
        };
        MissionFormatException e = catchThrowableOfType(MissionFormatException.class,
                () -> QgcWplReader.read(NAME, broken));
        assertThat(e.line()).isZero();
        assertThat(e.reason()).isEqualTo("cannot read file: device gone");
    }

    /** Returns a WPL file: the header, then {@code lines} with spaces turned into tabs. */
    static String tabs(String... lines) {
        return QgcWplReader.HEADER + "\n" + dataLines(lines);
    }

    private static String dataLines(String... lines) {
        return Arrays.stream(lines)
                .map(line -> line.replace(' ', '\t'))
                .collect(Collectors.joining("\n")) + "\n";
    }

    private static String expand(String shorthand) {
        return switch (shorthand) {
            case "H" -> HOME;
            case "T" -> TAKEOFF;
            case "W" -> WAYPOINT;
            default -> shorthand;
        };
    }

    static Path resource(String name) throws URISyntaxException {
        return Path.of(QgcWplReaderTest.class.getResource("/missions/" + name).toURI());
    }

    private static Mission read(String text) throws MissionFormatException {
        return QgcWplReader.read(NAME, new StringReader(text));
    }

    private static MissionFormatException rejected(String text) {
        MissionFormatException e = catchThrowableOfType(MissionFormatException.class,
                () -> read(text));
        assertThat(e).as("rejection of%n%s", text).isNotNull();
        assertThat(e.file()).isEqualTo(Path.of(NAME));
        return e;
    }
}
