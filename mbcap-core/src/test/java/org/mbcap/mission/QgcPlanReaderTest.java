package org.mbcap.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.io.ByteArrayInputStream;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.mbcap.geo.GeoPoint;

class QgcPlanReaderTest {

    private static final String NAME = "test.plan";
    private static final String TAKEOFF = item(22, 3, "0, 0, 0, null, 39.48, -0.34, 20");
    private static final String WAYPOINT = item(16, 3, "0, 0, 0, null, 39.49, -0.35, 25");

    @Test
    void readsTheSamplePlanAsQgroundcontrolFourWritesIt() throws Exception {
        Mission mission = QgcPlanReader.read(QgcWplReaderTest.resource("survey-area.plan"));

        assertThat(mission.home()).contains(new GeoPoint(39.482594, -0.346265, 12.37));
        // hoverSpeed (5), not cruiseSpeed (15, QGroundControl's fixed-wing speed).
        assertThat(mission.plannedSpeed()).contains(5.0);
        assertThat(mission.items()).extracting(MissionItem::command).containsExactly(
                MissionCommand.TAKEOFF, MissionCommand.WAYPOINT, MissionCommand.WAYPOINT,
                MissionCommand.SPLINE_WAYPOINT, MissionCommand.RETURN_TO_LAUNCH);
        assertThat(mission.items().get(0)).isEqualTo(MissionItem.of(MissionCommand.TAKEOFF,
                MissionFrame.GLOBAL_RELATIVE_ALT, new GeoPoint(39.482594, -0.346265, 50)));
        assertThat(mission.items().get(2)).isEqualTo(new MissionItem(MissionCommand.WAYPOINT,
                MissionFrame.GLOBAL_RELATIVE_ALT, new GeoPoint(39.4851097, -0.3431835, 45.5),
                3, 0, 0, 90, true));
        assertThat(mission.items().get(4)).isEqualTo(MissionItem.of(
                MissionCommand.RETURN_TO_LAUNCH, MissionFrame.MISSION, new GeoPoint(0, 0, 0)));
    }

    @Test
    void nullFirstFourParamsMeanZero() throws Exception {
        Mission mission = read(plan(item(22, 3, "null, null, null, null, 39.48, -0.34, 20"),
                WAYPOINT));
        MissionItem takeoff = mission.items().get(0);
        assertThat(List.of(takeoff.param1(), takeoff.param2(), takeoff.param3(),
                takeoff.param4())).containsOnly(0.0);
    }

    @Test
    void homeAndSpeedAreOptional() throws Exception {
        Mission mission = read("""
                {"fileType": "Plan", "mission": {"items": [%s, %s]}}
                """.formatted(TAKEOFF, WAYPOINT));
        assertThat(mission.home()).isEmpty();
        assertThat(mission.plannedSpeed()).isEmpty();
        assertThat(mission.items()).hasSize(2);
    }

    @Test
    void utf16InputIsDetected() throws Exception {
        byte[] bytes = plan(TAKEOFF, WAYPOINT).getBytes(StandardCharsets.UTF_16);
        Mission mission = QgcPlanReader.read(NAME, new ByteArrayInputStream(bytes));
        assertThat(mission.items()).hasSize(2);
    }

    /**
     * Checks rejections of one item. The plan puts the take-off on line 5, a waypoint on line
     * 6, {@code badItem} on line 7 and another waypoint on line 8.
     */
    @ParameterizedTest(name = "{2}")
    @CsvSource(delimiter = '|', quoteCharacter = '`', textBlock = """
            {"type": "SimpleItem", "command": 177, "frame": 2, "params": [1, 2, 0, 0, 0, 0, 0], \
            "autoContinue": true} | 7 | command 177
            {"complexItemType": "survey", "polygon": [[1, 2], [3, 4]], "type": "ComplexItem", \
            "version": 5} | 7 | complex item 'survey' holds no generated items
            {"complexItemType": "StructureScan", "type": "ComplexItem", \
            "TransectStyleComplexItem": {"Items": []}} | 7 | complex item 'StructureScan' holds no
            {"type": "ComplexItem", "TransectStyleComplexItem": {"Items": [[1]]}} | 7 | \
            each item of TransectStyleComplexItem.Items must be a JSON object
            {"type": "Waypoint", "command": 16} | 7 | type 'Waypoint' is not supported
            {"command": 16, "frame": 3} | 7 | mission item has no "type"
            [16, 3] | 7 | each mission item must be a JSON object, found an array
            {"type": "SimpleItem", "frame": 3} | 7 | mission item has no "command"
            {"type": "SimpleItem", "command": 16} | 7 | mission item has no "frame"
            {"type": "SimpleItem", "command": "16", "frame": 3} | 7 | command must be an integer
            {"type": "SimpleItem", "command": 16.5, "frame": 3} | 7 | command must be an integer
            {"type": "SimpleItem", "command": 16, "frame": 1} | 7 | frame 1 is not supported
            {"type": "SimpleItem", "command": 16, "frame": 3} | 7 | mission item has no "params"
            `%1, "autoContinue": 1}` | 7 | autoContinue must be true or false, found 1
            `%1}` | 7 | mission item has no "autoContinue"
            `%2 "params": [0, 0, 0, 0, 39.5, -0.3], "autoContinue": true}` | 7 | 7 numbers, found 6
            `%2 "params": "none", "autoContinue": true}` | 7 | 7 numbers, found 'none'
            `%2 "params": [0, 0, 0, 0, null, -0.3, 9], "autoContinue": true}` | 7 | \
            params[4] (latitude) must be a number, found null
            `%2 "params": [0, 0, 0, 0, 39.5, -0.3, null], "autoContinue": true}` | 7 | \
            params[6] (altitude) must be a number
            `%2 "params": ["0", 0, 0, 0, 39.5, -0.3, 9], "autoContinue": true}` | 7 | \
            params[0] (param1) must be a number, found '0'
            `%2 "params": [0, 0, 0, 1e999, 39.5, -0.3, 9], "autoContinue": true}` | 7 | \
            params[3] (param4) must be finite
            `%2 "params": [0, 0, 0, 0, 95, -0.3, 9], "autoContinue": true}` | 7 | latitude 95.0
            `%2 "params": [0, 0, 0, 0, 39.5, 200, 9], "autoContinue": true}` | 7 | longitude 200.0
            `{"type": "SimpleItem", "command": 21, "frame": 2, "params": [0, 0, 0, 0, 0, 0, 0], \
            "autoContinue": true}` | 7 | 21 (LAND) is allowed only as the last navigation item
            `{"type": "SimpleItem", "command": 16, "command": 16}` | 7 | Duplicate field 'command'
            """)
    void badItemIsRejectedAtItsLine(String badItem, int line, String reason) {
        String expanded = badItem
                .replace("%1", "{\"type\": \"SimpleItem\", \"command\": 16, \"frame\": 3,"
                        + " \"params\": [0, 0, 0, 0, 39.5, -0.3, 9]")
                .replace("%2", "{\"type\": \"SimpleItem\", \"command\": 16, \"frame\": 3,");
        checkRejected(plan(TAKEOFF, WAYPOINT, expanded, WAYPOINT), line, reason);
    }

    @Test
    void complexItemIsRejectedAtTheLineOfItsObjectNotOfItsType() throws Exception {
        String text = Files.readString(QgcWplReaderTest.resource("survey-area.plan"));
        // The third item's object opens on line 77 and its "type" is on line 94.
        String complex = text.replace("""
                "doJumpId": 3,""", """
                "complexItemType": "survey", "polygon": [[1, 2], [3, 4]],""")
                .replaceFirst("(?s)(\"complexItemType.*?)\"SimpleItem\"", "$1\"ComplexItem\"");
        checkRejected(complex, 77, "complex item 'survey' holds no generated items");
    }

    /**
     * Checks that a broken rule points at the token that breaks it, in the sample as QGC lays it
     * out: one field, and one parameter, a line.
     */
    @ParameterizedTest(name = "{3}")
    @CsvSource(delimiter = '|', textBlock = """
            "frame": 3, | "frame": 0, | 46 | the take-off must use frame 3
            "command": 22, | "command": 16, | 44 | found command 16 (WAYPOINT)
            -0.346265,\\n                    50 | -0.346265,\\n                    0 | 54 | \
            the take-off altitude must be > 0 m, found 0.0
            39.4838512, | 39.4838512e3, | 71 | latitude 39483.8512 is outside
            -0.3447261, | -200.5, | 72 | longitude -200.5 is outside
            """)
    void ruleBreakInTheSampleIsRejectedAtTheLineOfItsToken(String find, String replacement,
            int line, String reason) throws Exception {
        String text = Files.readString(QgcWplReaderTest.resource("survey-area.plan"));
        String broken = text.replaceFirst(Pattern.quote(find.replace("\\n", "\n")),
                Matcher.quoteReplacement(replacement.replace("\\n", "\n")));
        assertThat(broken).isNotEqualTo(text);
        checkRejected(broken, line, reason);
    }

    @Test
    void unsupportedCommandIsRejectedAtTheLineOfTheCommandToken() throws Exception {
        String text = Files.readString(QgcWplReaderTest.resource("survey-area.plan"));
        // The second item's object opens on line 58; its command is on line 63.
        String doJump = text.replaceFirst("\"command\": 16,", "\"command\": 177,");
        checkRejected(doJump, 63, "command 177 is not supported: DO_JUMP repeats part of the"
                + " mission");
    }

    @ParameterizedTest(name = "{2}")
    @CsvSource(delimiter = '|', quoteCharacter = '`', textBlock = """
            `` | 1 | file is empty
            [1, 2] | 1 | a .plan file is a JSON object, found an array
            {"fileType": "GeoFence", "mission": {}} | 1 | fileType must be "Plan", found 'GeoFence'
            {"fileType": 1, "mission": {}} | 1 | fileType must be "Plan", found 1
            {"mission": {"items": [%T, %W]}} | 1 | no "fileType"
            {"fileType": "Plan"} | 1 | no "mission" object
            {"fileType": "Plan", "mission": []} | 1 | mission must be a JSON object, found an array
            {"fileType": "Plan", "mission": {"version": 1}} | 1 | mission version 1 is not
            {"fileType": "Plan",\\n"mission": {}} | 2 | mission has no "items" array
            {"fileType": "Plan", "mission": {"items": []}} | 1 | mission has no items
            {"fileType": "Plan", "mission": {"items": [%T]}} | 1 | \
            at least one waypoint after the take-off
            {"fileType": "Plan", "mission": {"hoverSpeed": 0}} | 1 | hoverSpeed must be > 0 m/s
            {"fileType": "Plan", "mission": {"hoverSpeed": "fast"}} | 1 | \
            hoverSpeed must be a number
            {"fileType": "Plan",\\n"mission": {"plannedHomePosition": [1, 2]}} | 2 | \
            found 2 elements
            {"fileType": "Plan", "mission": {"plannedHomePosition": [1, 2, 3, 4]}} | 1 | \
            more than 3
            {"fileType": "Plan", "mission": {"plannedHomePosition": [1, null, 3]}} | 1 | \
            plannedHomePosition[1] must be a number, found null
            {"fileType": "Plan", "mission": {"plannedHomePosition": [100, 0, 3]}} | 1 | \
            latitude 100.0
            {"fileType": "Plan",\\n"mission": {"items": [%T, %W]}} x | 2 | not valid JSON
            {"fileType": "Plan", "mission": {"items": [%T, %W]}} {} | 1 | unexpected content after
            {"fileType": "Plan",\\n\\n"mission": {"items": [%T, | 3 | \
            not valid JSON: Unexpected end
            {"fileType": "Plan", "version": NaN} | 1 | not valid JSON
            """)
    void badDocumentIsRejectedAtItsLine(String document, int line, String reason) {
        String expanded = document.replace("\\n", "\n").replace("%T", TAKEOFF)
                .replace("%W", WAYPOINT);
        checkRejected(expanded, line, reason);
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', textBlock = """
            {"fileType": "Plan", "mission": {"items": [ | \
            not valid JSON: Unexpected end-of-input: expected close marker for Array
            {"fileType": "Plan", "version": NaN} | not valid JSON: Non-standard token 'NaN'
            """)
    void syntaxErrorReasonLeavesOutJacksonHintsForProgrammers(String document, String reason) {
        MissionFormatException e = catchThrowableOfType(MissionFormatException.class,
                () -> read(document));
        assertThat(e.reason()).isEqualTo(reason);
    }

    @Test
    void missingFileIsRejectedAtLineZero() {
        MissionFormatException e = catchThrowableOfType(MissionFormatException.class,
                () -> QgcPlanReader.read(Path.of("nowhere/mission.plan")));
        assertThat(e.getMessage())
                .isEqualTo("nowhere/mission.plan:0: cannot read file: no such file");
    }

    @Test
    void invalidUtf8IsRejectedNotThrownAsIoError() {
        byte[] bytes = {'{', '"', (byte) 0xC3, (byte) 0x28, '"', ':', '1', '}'};
        MissionFormatException e = catchThrowableOfType(MissionFormatException.class,
                () -> QgcPlanReader.read(NAME, new ByteArrayInputStream(bytes)));
        assertThat(e.line()).isEqualTo(1);
        assertThat(e.reason()).startsWith("not valid JSON");
    }

    /** Returns a plan whose items start on line 5, one item a line. */
    private static String plan(String... items) {
        return """
                {"fileType": "Plan", "version": 1,
                 "mission": {"version": 2, "cruiseSpeed": 15, "hoverSpeed": 5,
                  "plannedHomePosition": [39.48, -0.34, 10],
                  "items": [
                """ + String.join(",\n", items) + "\n]}}\n";
    }

    private static String item(int command, int frame, String params) {
        return "{\"type\": \"SimpleItem\", \"command\": " + command + ", \"frame\": " + frame
                + ", \"params\": [" + params + "], \"autoContinue\": true, \"doJumpId\": 1}";
    }

    private static Mission read(String text) throws MissionFormatException {
        return QgcPlanReader.read(NAME, new StringReader(text));
    }

    private static void checkRejected(String text, int line, String reason) {
        MissionFormatException e = catchThrowableOfType(MissionFormatException.class,
                () -> read(text));
        assertThat(e).as("rejection of%n%s", text).isNotNull();
        assertThat(e.reason()).contains(reason);
        assertThat(e.line()).as(e.getMessage()).isEqualTo(line);
        assertThat(e.file()).isEqualTo(Path.of(NAME));
    }
}
