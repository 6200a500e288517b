package org.mbcap.sim.scenario;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Iterator;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.TreeSet;

/**
 * Reads the fields of one JSON object of a scenario, knowing its path in the document, so
 * that every rejection names the file, the field and the reason.
 */
final class JsonFields {

    private final Path file;
    private final String path;
    private final JsonNode node;

    JsonFields(Path file, String path, JsonNode node) throws ScenarioException {
        this.file = file;
        this.path = path;
        this.node = node;
        if (node == null || !node.isObject()) {
            throw fail("", "must be a JSON object");
        }
    }

    String path() {
        return path;
    }

    Path fieldsFile() {
        return file;
    }

    JsonNode node() {
        return node;
    }

    /** Rejects any field not in {@code known}. */
    void allowOnly(String... known) throws ScenarioException {
        Set<String> allowed = new TreeSet<>(Arrays.asList(known));
        Iterator<String> names = node.fieldNames();
        while (names.hasNext()) {
            String name = names.next();
            if (!allowed.contains(name)) {
                throw fail(name, "unknown field (known fields: " + String.join(", ", allowed)
                        + ")");
            }
        }
    }

    boolean has(String key) {
        return node.has(key) && !node.get(key).isNull();
    }

    String text(String key, String fallback) throws ScenarioException {
        if (!has(key)) {
            return fallback;
        }
        JsonNode v = node.get(key);
        if (!v.isTextual()) {
            throw fail(key, "must be a string, was " + v);
        }
        return v.asText();
    }

    String requiredText(String key) throws ScenarioException {
        if (!has(key)) {
            throw fail(key, "is required");
        }
        return text(key, null);
    }

    double number(String key, double fallback, double min, double max, String unit)
            throws ScenarioException {
        if (!has(key)) {
            return fallback;
        }
        return number(key, min, max, unit);
    }

    double requiredNumber(String key, double min, double max, String unit)
            throws ScenarioException {
        if (!has(key)) {
            throw fail(key, "is required");
        }
        return number(key, min, max, unit);
    }

    private double number(String key, double min, double max, String unit)
            throws ScenarioException {
        JsonNode v = node.get(key);
        if (!v.isNumber()) {
            throw fail(key, "must be a number, was " + v);
        }
        double d = v.asDouble();
        if (!(d >= min && d <= max)) {
            throw fail(key, "must be within " + fmt(min) + "-" + fmt(max) + unit + ", was "
                    + v.asText());
        }
        return d;
    }

    long integer(String key, long fallback) throws ScenarioException {
        if (!has(key)) {
            return fallback;
        }
        JsonNode v = node.get(key);
        if (!v.isIntegralNumber() || !v.canConvertToLong()) {
            throw fail(key, "must be an integer, was " + v);
        }
        return v.asLong();
    }

    boolean bool(String key, boolean fallback) throws ScenarioException {
        if (!has(key)) {
            return fallback;
        }
        JsonNode v = node.get(key);
        if (!v.isBoolean()) {
            throw fail(key, "must be true or false, was " + v);
        }
        return v.asBoolean();
    }

    Optional<JsonFields> object(String key) throws ScenarioException {
        if (!has(key)) {
            return Optional.empty();
        }
        return Optional.of(new JsonFields(file, child(key), node.get(key)));
    }

    /** Returns the elements of array {@code key}; the array must not be empty. */
    List<JsonNode> array(String key) throws ScenarioException {
        JsonNode v = node.get(key);
        if (v == null || !v.isArray()) {
            throw fail(key, "must be an array");
        }
        if (v.isEmpty()) {
            throw fail(key, "must not be empty");
        }
        List<JsonNode> out = new ArrayList<>();
        v.forEach(out::add);
        return out;
    }

    String child(String key) {
        return path.isEmpty() ? key : path + "." + key;
    }

    ScenarioException fail(String key, String reason) {
        String field = key.isEmpty() ? path : child(key);
        return new ScenarioException(file, field, reason);
    }

    private static String fmt(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e15 ? Long.toString((long) v)
                : Double.toString(v);
    }
}
