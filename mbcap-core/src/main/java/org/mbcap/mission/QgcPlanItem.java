package org.mbcap.mission;

import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonToken;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.mbcap.geo.GeoPoint;
import org.mbcap.mission.MissionRules.LocatedItem;

/**
 * Reads one item object of a {@code .plan} mission. The fields are collected first and checked
 * once the object has ended, so that a complex item is reported as one, whatever other fields it
 * carries and in whatever order.
 */
final class QgcPlanItem {

    private static final int PARAM_COUNT = 7;
    private static final int LATITUDE = 4;
    private static final int LONGITUDE = 5;
    private static final int ALTITUDE = 6;
    private static final String[] PARAM_NAMES = {"params[0] (param1)", "params[1] (param2)",
        "params[2] (param3)", "params[3] (param4)", "params[4] (latitude)",
        "params[5] (longitude)", "params[6] (altitude)"};

    /** Holds one scalar JSON value with its line; {@code text} is null for objects and arrays. */
    private record Value(JsonToken token, String text, double number, int line) {

        boolean isNumber() {
            return token == JsonToken.VALUE_NUMBER_INT || token == JsonToken.VALUE_NUMBER_FLOAT;
        }

        String describe() {
            if (token == JsonToken.START_OBJECT) {
                return "an object";
            }
            if (token == JsonToken.START_ARRAY) {
                return "an array";
            }
            return token == JsonToken.VALUE_STRING ? MissionFormatException.quote(text) : text;
        }
    }

    private final Path file;
    private final JsonParser json;
    private final int itemLine;

    private Value type;
    private Value command;
    private Value frame;
    private Value autoContinue;
    private Value paramsStart;
    private List<Value> params;

    /** Prepares to read the item whose START_OBJECT is the parser's current token. */
    QgcPlanItem(Path file, JsonParser json) {
        this.file = file;
        this.json = json;
        this.itemLine = json.currentTokenLocation().getLineNr();
    }

    /** Reads up to the item's END_OBJECT and returns the checked item. */
    LocatedItem read() throws IOException, MissionFormatException {
        while (json.nextToken() == JsonToken.FIELD_NAME) {
            String name = json.currentName();
            json.nextToken();
            switch (name) {
                case "type" -> type = capture();
                case "command" -> command = capture();
                case "frame" -> frame = capture();
                case "autoContinue" -> autoContinue = capture();
                case "params" -> readParams();
                default -> json.skipChildren();
            }
        }
        checkType();
        MissionCommand missionCommand = MissionRules.command(
                integer(command, "command"), file, command.line());
        MissionFrame missionFrame = MissionRules.frame(integer(frame, "frame"), file,
                frame.line());
        double[] values = paramValues();
        // Each coordinate is checked at its own token: QGC writes one parameter a line.
        MissionRules.checkLatitude(values[LATITUDE], file, params.get(LATITUDE).line());
        MissionRules.checkLongitude(values[LONGITUDE], file, params.get(LONGITUDE).line());
        GeoPoint position = new GeoPoint(values[LATITUDE], values[LONGITUDE], values[ALTITUDE]);
        MissionItem item = new MissionItem(missionCommand, missionFrame, position, values[0],
                values[1], values[2], values[3], autoContinue());
        return new LocatedItem(item, command.line(), frame.line(), params.get(ALTITUDE).line());
    }

    private void checkType() throws MissionFormatException {
        if (type == null) {
            throw reject(itemLine, "mission item has no \"type\"");
        }
        if ("ComplexItem".equals(type.text())) {
            throw reject(itemLine, "complex items (Survey/Corridor) are not supported; convert"
                    + " them to waypoints in QGroundControl");
        }
        if (!"SimpleItem".equals(type.text())) {
            throw reject(type.line(), "mission item type " + type.describe()
                    + " is not supported; expected \"SimpleItem\"");
        }
    }

    private int integer(Value value, String name) throws MissionFormatException {
        if (value == null) {
            throw reject(itemLine, "mission item has no \"" + name + "\"");
        }
        if (value.token() != JsonToken.VALUE_NUMBER_INT || value.number() != (int) value.number()) {
            throw reject(value.line(), name + " must be an integer, found " + value.describe());
        }
        return (int) value.number();
    }

    private boolean autoContinue() throws MissionFormatException {
        if (autoContinue == null) {
            throw reject(itemLine, "mission item has no \"autoContinue\"");
        }
        if (autoContinue.token() != JsonToken.VALUE_TRUE
                && autoContinue.token() != JsonToken.VALUE_FALSE) {
            throw reject(autoContinue.line(), "autoContinue must be true or false, found "
                    + autoContinue.describe());
        }
        return autoContinue.token() == JsonToken.VALUE_TRUE;
    }

    private void readParams() throws IOException {
        if (json.currentToken() != JsonToken.START_ARRAY) {
            paramsStart = capture();
            params = null;
            return;
        }
        paramsStart = new Value(JsonToken.START_ARRAY, null, Double.NaN,
                json.currentTokenLocation().getLineNr());
        params = new ArrayList<>();
        // Jackson reports an unclosed array at the end of input; the null check only makes
        // sure a parser that does not can never spin here.
        for (JsonToken token = json.nextToken(); token != JsonToken.END_ARRAY && token != null;
                token = json.nextToken()) {
            params.add(capture());
        }
    }

    /**
     * Returns the seven parameters. QGC writes {@code null} for a NaN parameter ("no change",
     * usually the yaw), which for param1..param4 means 0 here; a position cannot be null.
     */
    private double[] paramValues() throws MissionFormatException {
        if (paramsStart == null) {
            throw reject(itemLine, "mission item has no \"params\"");
        }
        if (params == null || params.size() != PARAM_COUNT) {
            throw reject(paramsStart.line(), "params must be an array of " + PARAM_COUNT
                    + " numbers, found " + (params == null ? paramsStart.describe()
                            : params.size() + " elements"));
        }
        double[] values = new double[PARAM_COUNT];
        for (int i = 0; i < PARAM_COUNT; i++) {
            Value param = params.get(i);
            if (param.token() == JsonToken.VALUE_NULL && i < LATITUDE) {
                values[i] = 0;
            } else if (!param.isNumber()) {
                throw reject(param.line(), PARAM_NAMES[i] + " must be a number, found "
                        + param.describe());
            } else if (!Double.isFinite(param.number())) {
                throw reject(param.line(), PARAM_NAMES[i] + " must be finite, found "
                        + param.text());
            } else {
                values[i] = param.number();
            }
        }
        return values;
    }

    /** Captures the current value; an object or array is skipped and kept only as its kind. */
    private Value capture() throws IOException {
        JsonToken token = json.currentToken();
        int line = json.currentTokenLocation().getLineNr();
        if (token == JsonToken.START_OBJECT || token == JsonToken.START_ARRAY) {
            json.skipChildren();
            return new Value(token, null, Double.NaN, line);
        }
        double number = token == JsonToken.VALUE_NUMBER_INT || token == JsonToken.VALUE_NUMBER_FLOAT
                ? json.getDoubleValue() : Double.NaN;
        return new Value(token, json.getText(), number, line);
    }

    private MissionFormatException reject(int line, String reason) {
        return new MissionFormatException(file, line, reason);
    }
}
