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
 * once the object has ended, so that an item is judged as a whole, whatever fields it carries
 * and in whatever order.
 *
 * <p>A simple item gives one mission item: seven {@code params} (param1..4, latitude, longitude,
 * altitude), or, as older QGroundControl wrote it, four {@code params} and a {@code coordinate}.
 * A complex item (survey, corridor scan) gives the items QGroundControl generated for it and
 * saved in {@code TransectStyleComplexItem.Items}, which are what it uploads
 * ({@code TransectStyleComplexItem::appendMissionItems}); mbcap does not regenerate them.
 */
final class QgcPlanItem {

    private static final int PARAM_COUNT = 7;
    private static final int OLD_PARAM_COUNT = 4;
    /** QGroundControl's AltitudeMode of a terrain-following item (QGroundControlQmlGlobal). */
    private static final int CALC_ABOVE_TERRAIN = 3;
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
    private Value coordinateStart;
    private List<Value> coordinate;
    private Value altitudeMode;
    private Value complexType;
    private List<LocatedItem> generated;

    /** Prepares to read the item whose START_OBJECT is the parser's current token. */
    QgcPlanItem(Path file, JsonParser json) {
        this.file = file;
        this.json = json;
        this.itemLine = json.currentTokenLocation().getLineNr();
    }

    /** Reads up to the item's END_OBJECT and returns the checked items it stands for. */
    List<LocatedItem> read() throws IOException, MissionFormatException {
        while (json.nextToken() == JsonToken.FIELD_NAME) {
            String name = json.currentName();
            json.nextToken();
            switch (name) {
                case "type" -> type = capture();
                case "command" -> command = capture();
                case "frame" -> frame = capture();
                case "autoContinue" -> autoContinue = capture();
                case "params" -> readParams();
                case "coordinate" -> readCoordinate();
                case "AltitudeMode" -> altitudeMode = capture();
                case "complexItemType" -> complexType = capture();
                case "TransectStyleComplexItem" -> readTransects();
                default -> json.skipChildren();
            }
        }
        if (type == null) {
            throw reject(itemLine, "mission item has no \"type\"");
        }
        if ("ComplexItem".equals(type.text())) {
            return complexItems();
        }
        if (!"SimpleItem".equals(type.text())) {
            throw reject(type.line(), "mission item type " + type.describe()
                    + " is not supported; expected \"SimpleItem\" or \"ComplexItem\"");
        }
        return List.of(simpleItem());
    }

    private LocatedItem simpleItem() throws MissionFormatException {
        MissionCommand missionCommand = MissionRules.command(
                integer(command, "command"), file, command.line());
        MissionFrame missionFrame = MissionRules.frame(integer(frame, "frame"), file,
                frame.line());
        Position at = coordinate != null || coordinateStart != null ? oldPosition()
                : new Position(paramValues(missionCommand, PARAM_COUNT), params);
        double[] values = at.values();
        // Each coordinate is checked at its own token: QGC writes one parameter a line.
        MissionRules.checkLatitude(values[LATITUDE], file, at.line(LATITUDE));
        MissionRules.checkLongitude(values[LONGITUDE], file, at.line(LONGITUDE));
        GeoPoint position = new GeoPoint(values[LATITUDE], values[LONGITUDE], values[ALTITUDE]);
        MissionItem item = new MissionItem(missionCommand, missionFrame, position, values[0],
                values[1], values[2], values[3], autoContinue());
        return new LocatedItem(item, command.line(), frame.line(), at.line(ALTITUDE));
    }

    /** The seven parameter values and the tokens latitude, longitude and altitude came from. */
    private record Position(double[] values, List<Value> tokens) {

        int line(int index) {
            return tokens.get(tokens.size() == PARAM_COUNT ? index : index - LATITUDE).line();
        }
    }

    /** Reads the older item form: four params and a {@code coordinate} [lat, lon, alt]. */
    private Position oldPosition() throws MissionFormatException {
        if (coordinate == null || coordinate.size() != 3) {
            throw reject(coordinateStart.line(), "coordinate must be [latitude, longitude,"
                    + " altitude], found " + (coordinate == null ? coordinateStart.describe()
                            : coordinate.size() + " elements"));
        }
        double[] four = paramValues(null, OLD_PARAM_COUNT);
        double[] values = new double[PARAM_COUNT];
        System.arraycopy(four, 0, values, 0, OLD_PARAM_COUNT);
        for (int i = 0; i < 3; i++) {
            Value v = coordinate.get(i);
            if (!v.isNumber() || !Double.isFinite(v.number())) {
                throw reject(v.line(), PARAM_NAMES[LATITUDE + i] + " must be a finite number,"
                        + " found " + v.describe());
            }
            values[LATITUDE + i] = v.number();
        }
        return new Position(values, coordinate);
    }

    /** Returns the items QGroundControl generated for a complex item, in their order. */
    private List<LocatedItem> complexItems() throws MissionFormatException {
        String kind = complexType == null ? "" : complexType.describe() + " ";
        if (generated == null || generated.isEmpty()) {
            throw reject(itemLine, "complex item " + kind + "holds no generated items"
                    + " (TransectStyleComplexItem.Items): QGroundControl saves them for"
                    + " surveys and corridor scans it has computed; open and save the plan in"
                    + " QGroundControl, or convert the item to waypoints there");
        }
        return generated;
    }

    private void readTransects() throws IOException, MissionFormatException {
        if (json.currentToken() != JsonToken.START_OBJECT) {
            json.skipChildren();
            return;
        }
        while (json.nextToken() == JsonToken.FIELD_NAME) {
            String name = json.currentName();
            json.nextToken();
            if ("Items".equals(name) && json.currentToken() == JsonToken.START_ARRAY) {
                generated = new ArrayList<>();
                while (json.nextToken() == JsonToken.START_OBJECT) {
                    generated.addAll(new QgcPlanItem(file, json).read());
                }
                if (json.currentToken() != JsonToken.END_ARRAY) {
                    throw reject(json.currentTokenLocation().getLineNr(), "each item of"
                            + " TransectStyleComplexItem.Items must be a JSON object");
                }
            } else {
                json.skipChildren();
            }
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
        paramsStart = arrayStart();
        params = arrayValues();
    }

    private void readCoordinate() throws IOException {
        if (json.currentToken() != JsonToken.START_ARRAY) {
            coordinateStart = capture();
            coordinate = null;
            return;
        }
        coordinateStart = arrayStart();
        coordinate = arrayValues();
    }

    private Value arrayStart() {
        return new Value(JsonToken.START_ARRAY, null, Double.NaN,
                json.currentTokenLocation().getLineNr());
    }

    private List<Value> arrayValues() throws IOException {
        List<Value> values = new ArrayList<>();
        // Jackson reports an unclosed array at the end of input; the null check only makes
        // sure a parser that does not can never spin here.
        for (JsonToken token = json.nextToken(); token != JsonToken.END_ARRAY && token != null;
                token = json.nextToken()) {
            values.add(capture());
        }
        return values;
    }

    /**
     * Returns the first {@code count} parameters. QGC writes {@code null} for a NaN parameter
     * ("no change", usually the yaw), which for param1..param4 means 0 here, and for the position
     * of a command that has none (a camera item) too; the position of a navigation item
     * cannot be null.
     *
     * @param command the item's command, or null when the position comes from elsewhere
     */
    private double[] paramValues(MissionCommand command, int count)
            throws MissionFormatException {
        if (paramsStart == null) {
            throw reject(itemLine, "mission item has no \"params\"");
        }
        if (params == null || params.size() != count) {
            throw reject(paramsStart.line(), "params must be an array of " + count
                    + " numbers, found " + (params == null ? paramsStart.describe()
                            : params.size() + " elements"));
        }
        boolean positionMayBeNull = command != null && !command.usesPosition();
        double[] values = new double[count];
        for (int i = 0; i < count; i++) {
            Value param = params.get(i);
            if (param.token() == JsonToken.VALUE_NULL && (i < LATITUDE || positionMayBeNull)) {
                values[i] = 0;
            } else if (param.token() == JsonToken.VALUE_NULL && i == ALTITUDE
                    && altitudeMode != null && altitudeMode.number() == CALC_ABOVE_TERRAIN) {
                throw reject(param.line(), "the altitude is null: QGroundControl saves the"
                        + " altitude of a terrain-following item (AltitudeMode 3) only once it"
                        + " has the terrain's height, and mbcap has no terrain model; save the"
                        + " plan in QGroundControl with terrain data, or give the item a"
                        + " relative altitude");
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
