package org.mbcap.sim.study;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.json.JsonMapper;

/**
 * Turns what a study keeps of a run (a record of numbers and words) into JSON and back. Doubles
 * are written in their shortest exact form, NaN and the infinities as the strings Jackson reads
 * back, so a result read back is the result that was written, to the bit.
 */
public final class ResultJson {

    private static final ObjectMapper JSON = JsonMapper.builder().build();

    private ResultJson() {
    }

    /** Returns {@code value} as JSON. */
    public static JsonNode toJson(Object value) {
        return JSON.valueToTree(value);
    }

    /** Returns {@code json} as a {@code type}. */
    public static <T> T fromJson(JsonNode json, Class<T> type) {
        try {
            return JSON.treeToValue(json, type);
        } catch (JsonProcessingException e) {
            throw new IllegalArgumentException("a result does not read as "
                    + type.getSimpleName() + ": " + e.getOriginalMessage(), e);
        }
    }

    /** Returns {@code json} on one line. */
    static String line(JsonNode json) {
        try {
            return JSON.writeValueAsString(json);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("JSON cannot be written: " + e.getMessage(), e);
        }
    }

    /** Parses one line of JSON. */
    static JsonNode parse(String text) throws JsonProcessingException {
        return JSON.readTree(text);
    }

    /** Returns an empty JSON object to fill. */
    static com.fasterxml.jackson.databind.node.ObjectNode object() {
        return JSON.createObjectNode();
    }
}
