package org.mbcap.protocol;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.exc.UnrecognizedPropertyException;
import com.fasterxml.jackson.databind.json.JsonMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;

/**
 * Reads and writes {@link MbcapParams} as JSON.
 *
 * <p>A document is either complete (every field, as {@link #toJson} writes it) or starts from
 * a preset and overrides some fields: {@code {"preset": "MBCAP-e", "riskDistance": 25}}.
 * Unknown fields, missing fields of a complete document and out-of-range values are rejected
 * with the field and the reason.
 */
public final class MbcapParamsJson {

    private static final String PRESET = "preset";

    private static final ObjectMapper MAPPER = JsonMapper.builder()
            .enable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES)
            .enable(DeserializationFeature.FAIL_ON_NULL_CREATOR_PROPERTIES)
            .enable(DeserializationFeature.FAIL_ON_MISSING_CREATOR_PROPERTIES)
            .enable(DeserializationFeature.FAIL_ON_NULL_FOR_PRIMITIVES)
            .enable(SerializationFeature.INDENT_OUTPUT)
            .build();

    private MbcapParamsJson() {
    }

    /** Returns {@code params} as an indented JSON document with every field. */
    public static String toJson(MbcapParams params) {
        try {
            return MAPPER.writeValueAsString(params);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("cannot serialise parameters", e);
        }
    }

    /** Returns {@code params} as a JSON tree with every field. */
    public static ObjectNode toTree(MbcapParams params) {
        return MAPPER.valueToTree(params);
    }

    /**
     * Parses a complete document or a preset with overrides.
     *
     * @throws IllegalArgumentException naming the field and the reason
     */
    public static MbcapParams fromJson(String json) {
        JsonNode tree;
        try {
            tree = MAPPER.readTree(json);
        } catch (JsonProcessingException e) {
            throw new IllegalArgumentException("not valid JSON: " + e.getOriginalMessage(), e);
        }
        return fromTree(tree);
    }

    /** Parses a complete document or a preset with overrides, given as a tree. */
    public static MbcapParams fromTree(JsonNode tree) {
        if (tree == null || !tree.isObject()) {
            throw new IllegalArgumentException("parameters must be a JSON object");
        }
        if (tree.has(PRESET)) {
            ObjectNode overrides = ((ObjectNode) tree).deepCopy();
            JsonNode preset = overrides.remove(PRESET);
            if (!preset.isTextual()) {
                throw new IllegalArgumentException("preset must be \"MBCAP-e\" or \"MBCAP-i\"");
            }
            return withOverrides(MbcapParams.preset(preset.asText()), overrides);
        }
        return convert(tree);
    }

    /**
     * Returns {@code base} with the fields of {@code overrides} replaced (nested objects such as
     * the brake model are replaced whole).
     *
     * @throws IllegalArgumentException for an unknown field or an invalid value
     */
    public static MbcapParams withOverrides(MbcapParams base, JsonNode overrides) {
        if (overrides == null || overrides.isNull() || overrides.isEmpty()) {
            return base;
        }
        if (!overrides.isObject()) {
            throw new IllegalArgumentException("parameter overrides must be a JSON object");
        }
        ObjectNode merged = toTree(base);
        for (Map.Entry<String, JsonNode> f : overrides.properties()) {
            if (!merged.has(f.getKey())) {
                throw new IllegalArgumentException("unknown parameter '" + f.getKey() + "'");
            }
            merged.set(f.getKey(), f.getValue());
        }
        return convert(merged);
    }

    /** Reads parameters from {@code file}; errors name the file. */
    public static MbcapParams load(Path file) throws IOException {
        String json = Files.readString(file);
        try {
            return fromJson(json);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(file + ": " + e.getMessage(), e);
        }
    }

    /** Writes every field of {@code params} to {@code file}. */
    public static void save(MbcapParams params, Path file) throws IOException {
        Files.writeString(file, toJson(params) + System.lineSeparator());
    }

    private static MbcapParams convert(JsonNode tree) {
        try {
            return MAPPER.treeToValue(tree, MbcapParams.class);
        } catch (UnrecognizedPropertyException e) {
            throw new IllegalArgumentException("unknown parameter '" + e.getPropertyName()
                    + "'", e);
        } catch (JsonProcessingException e) {
            Throwable cause = e.getCause();
            if (cause instanceof IllegalArgumentException iae) {
                throw new IllegalArgumentException(iae.getMessage(), e);
            }
            throw new IllegalArgumentException(e.getOriginalMessage(), e);
        }
    }
}
