package org.mbcap.mission;

import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonToken;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.mbcap.geo.GeoPoint;
import org.mbcap.mission.MissionRules.LocatedItem;

/**
 * Walks the tokens of one {@code .plan} document and builds its {@link Mission}, rejecting at
 * the line of the offending token. A streaming parser is used because Jackson's tree keeps no
 * line numbers.
 */
final class QgcPlanParser {

    private static final int MISSION_VERSION = 2;

    private final Path file;
    private final JsonParser json;

    private Optional<GeoPoint> home = Optional.empty();
    private final boolean guidedTakeoff;
    private Optional<Double> hoverSpeed = Optional.empty();
    private List<LocatedItem> items;
    private int itemsLine;

    QgcPlanParser(Path file, JsonParser json, boolean guidedTakeoff) {
        this.file = file;
        this.json = json;
        this.guidedTakeoff = guidedTakeoff;
    }

    /** Reads the whole document and returns its mission. */
    Mission plan() throws IOException, MissionFormatException {
        JsonToken first = json.nextToken();
        if (first == null) {
            throw reject(1, "file is empty; a .plan file is a JSON object");
        }
        if (first != JsonToken.START_OBJECT) {
            throw reject(line(), "a .plan file is a JSON object, found " + describe(first));
        }
        int rootLine = line();
        boolean sawFileType = false;
        boolean sawMission = false;
        while (json.nextToken() == JsonToken.FIELD_NAME) {
            String name = json.currentName();
            json.nextToken();
            switch (name) {
                case "fileType" -> {
                    checkFileType();
                    sawFileType = true;
                }
                case "mission" -> {
                    mission();
                    sawMission = true;
                }
                default -> json.skipChildren();
            }
        }
        if (json.nextToken() != null) {
            throw reject(line(), "unexpected content after the plan object");
        }
        if (!sawFileType) {
            throw reject(rootLine, "no \"fileType\"; a QGroundControl plan has \"fileType\":"
                    + " \"Plan\"");
        }
        if (!sawMission) {
            throw reject(rootLine, "no \"mission\" object");
        }
        MissionRules.Checked checked = MissionRules.check(file, items, itemsLine, guidedTakeoff);
        return new Mission(home, checked.items(), hoverSpeed, checked.warnings());
    }

    private void checkFileType() throws IOException, MissionFormatException {
        if (json.currentToken() != JsonToken.VALUE_STRING || !"Plan".equals(json.getText())) {
            throw reject(line(), "fileType must be \"Plan\", found "
                    + describe(json.currentToken()));
        }
    }

    private void mission() throws IOException, MissionFormatException {
        expect(JsonToken.START_OBJECT, "mission");
        int missionLine = line();
        while (json.nextToken() == JsonToken.FIELD_NAME) {
            String name = json.currentName();
            json.nextToken();
            switch (name) {
                case "version" -> checkVersion();
                case "hoverSpeed" -> hoverSpeed();
                case "plannedHomePosition" -> home = Optional.of(home());
                case "items" -> items();
                default -> json.skipChildren();
            }
        }
        if (items == null) {
            throw reject(missionLine, "mission has no \"items\" array");
        }
    }

    private void checkVersion() throws IOException, MissionFormatException {
        if (json.currentToken() != JsonToken.VALUE_NUMBER_INT
                || json.getNumberType() != JsonParser.NumberType.INT
                || json.getIntValue() != MISSION_VERSION) {
            throw reject(line(), "mission version " + describe(json.currentToken())
                    + " is not supported; expected " + MISSION_VERSION);
        }
    }

    /**
     * Reads the multicopter speed. QGroundControl writes two: hoverSpeed for multicopters and
     * cruiseSpeed for fixed wings (MissionSettingsItem); the copter flies hoverSpeed.
     */
    private void hoverSpeed() throws IOException, MissionFormatException {
        double speed = number("hoverSpeed");
        if (!(speed > 0)) {
            throw reject(line(), "hoverSpeed must be > 0 m/s, found " + speed);
        }
        hoverSpeed = Optional.of(speed);
    }

    private GeoPoint home() throws IOException, MissionFormatException {
        expect(JsonToken.START_ARRAY, "plannedHomePosition");
        int homeLine = line();
        double[] values = new double[3];
        int count = 0;
        while (json.nextToken() != JsonToken.END_ARRAY) {
            if (count == values.length) {
                throw reject(line(), "plannedHomePosition must be [latitude, longitude,"
                        + " altitude], found more than 3 elements");
            }
            values[count] = number("plannedHomePosition[" + count + "]");
            count++;
        }
        if (count < values.length) {
            throw reject(homeLine, "plannedHomePosition must be [latitude, longitude,"
                    + " altitude], found " + count + " elements");
        }
        return MissionRules.position(values[0], values[1], values[2], file, homeLine);
    }

    private void items() throws IOException, MissionFormatException {
        expect(JsonToken.START_ARRAY, "items");
        itemsLine = line();
        items = new ArrayList<>();
        while (json.nextToken() != JsonToken.END_ARRAY) {
            expect(JsonToken.START_OBJECT, "each mission item");
            items.addAll(new QgcPlanItem(file, json).read());
        }
    }

    private double number(String what) throws IOException, MissionFormatException {
        JsonToken token = json.currentToken();
        if (token != JsonToken.VALUE_NUMBER_INT && token != JsonToken.VALUE_NUMBER_FLOAT) {
            throw reject(line(), what + " must be a number, found " + describe(token));
        }
        double value = json.getDoubleValue();
        if (!Double.isFinite(value)) {
            throw reject(line(), what + " must be finite, found " + json.getText());
        }
        return value;
    }

    private void expect(JsonToken expected, String what)
            throws IOException, MissionFormatException {
        if (json.currentToken() != expected) {
            throw reject(line(), what + " must be a JSON "
                    + (expected == JsonToken.START_OBJECT ? "object" : "array")
                    + ", found " + describe(json.currentToken()));
        }
    }

    private int line() {
        return json.currentTokenLocation().getLineNr();
    }

    private MissionFormatException reject(int line, String reason) {
        return new MissionFormatException(file, line, reason);
    }

    /** Describes the current token for a reason: its text, or what kind of value it opens. */
    private String describe(JsonToken token) throws IOException {
        if (token == null) {
            return "the end of the file";
        }
        return switch (token) {
            case START_OBJECT -> "an object";
            case START_ARRAY -> "an array";
            case VALUE_STRING -> MissionFormatException.quote(json.getText());
            default -> json.getText();
        };
    }
}
