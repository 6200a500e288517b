package org.mbcap.sim.sweep;

import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.json.JsonMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Pattern;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioException;
import org.mbcap.sim.scenario.ScenarioLoader;

/**
 * Reads and checks a sweep file: every grid point is built and checked as a scenario before
 * anything flies, and a mistake names the file, the field and the reason, as scenario errors
 * do ({@code sweep.json: grid: point protocol=fast: scenario.json: protocol: must be ...}).
 */
public final class SweepLoader {

    private static final ObjectMapper JSON = JsonMapper.builder()
            .enable(JsonParser.Feature.STRICT_DUPLICATE_DETECTION).build();
    private static final Pattern FIELD = Pattern.compile(
            "[A-Za-z][A-Za-z0-9]*(\\.([A-Za-z][A-Za-z0-9]*|[0-9]+))*");
    private static final Pattern PLAIN_VALUE = Pattern.compile("[A-Za-z0-9._+-]{1,40}");
    private static final Pattern NAME = Pattern.compile("[A-Za-z0-9._-]+");
    /** A bound on the grid, so a typo in a count cannot make a study of a billion runs. */
    static final int MAX_RUNS = 1_000_000;

    private SweepLoader() {
    }

    /** Reads the sweep in {@code file}. */
    public static Sweep load(Path file) throws ScenarioException {
        Path sweepFile = file.toAbsolutePath().normalize();
        byte[] bytes = read(sweepFile, file, "");
        JsonNode root;
        try {
            root = JSON.readTree(bytes);
        } catch (JsonProcessingException e) {
            throw new ScenarioException(file, "", "not valid JSON: " + e.getOriginalMessage());
        } catch (IOException e) {
            throw new ScenarioException(file, "", "cannot read: " + e.getMessage());
        }
        if (root == null || !root.isObject()) {
            throw new ScenarioException(file, "", "a sweep is a JSON object");
        }
        for (Iterator<String> it = root.fieldNames(); it.hasNext();) {
            String k = it.next();
            if (!Set.of("name", "description", "scenario", "grid", "seeds").contains(k)) {
                throw new ScenarioException(file, k, "unknown field (known: name, description, "
                        + "scenario, grid, seeds)");
            }
        }
        String name = text(file, root, "name", stem(sweepFile));
        if (!NAME.matcher(name).matches()) {
            throw new ScenarioException(file, "name", "use letters, digits, '.', '_' and '-' "
                    + "only (it names files)");
        }
        String description = text(file, root, "description", "");
        if (!root.path("scenario").isTextual()) {
            throw new ScenarioException(file, "scenario", "required: the scenario file the grid "
                    + "changes, relative to the sweep");
        }
        Path scenarioFile = sweepFile.getParent().resolve(root.get("scenario").asText())
                .normalize();
        byte[] scenarioBytes = read(scenarioFile, file, "scenario");
        ObjectNode base;
        try {
            JsonNode s = JSON.readTree(scenarioBytes);
            if (s == null || !s.isObject()) {
                throw new ScenarioException(scenarioFile, "", "a scenario is a JSON object");
            }
            base = (ObjectNode) s;
        } catch (JsonProcessingException e) {
            throw new ScenarioException(scenarioFile, "", "not valid JSON: "
                    + e.getOriginalMessage());
        } catch (IOException e) {
            throw new ScenarioException(scenarioFile, "", "cannot read: " + e.getMessage());
        }
        List<Sweep.Axis> axes = axes(file, root.path("grid"));
        List<Long> seeds = seeds(file, root.get("seeds"), base.path("seed").asLong(1));
        long total = seeds.size();
        for (Sweep.Axis a : axes) {
            total *= a.values().size();
            if (total > MAX_RUNS) {
                throw new ScenarioException(file, "grid", "more than " + MAX_RUNS + " runs");
            }
        }
        List<Sweep.Point> points = new ArrayList<>();
        point(file, scenarioFile, base, axes, 0, new ArrayList<>(), points);
        return new Sweep(sweepFile, name, description, scenarioFile, axes, seeds, points,
                fingerprint(bytes, scenarioBytes));
    }

    private static List<Sweep.Axis> axes(Path file, JsonNode grid) throws ScenarioException {
        List<Sweep.Axis> axes = new ArrayList<>();
        if (grid.isMissingNode()) {
            return axes;
        }
        if (!grid.isObject()) {
            throw new ScenarioException(file, "grid", "an object: scenario field to the list "
                    + "of values it takes");
        }
        for (Iterator<Map.Entry<String, JsonNode>> it = grid.fields(); it.hasNext();) {
            Map.Entry<String, JsonNode> e = it.next();
            String field = e.getKey();
            String where = "grid." + field;
            if (!FIELD.matcher(field).matches()) {
                throw new ScenarioException(file, where, "a scenario field, as a dotted path "
                        + "(faults.beaconLoss, uavs.1.speed)");
            }
            if (field.equals("seed") || field.equals("name")) {
                throw new ScenarioException(file, where, field.equals("seed") ? "seeds are "
                        + "the sweep's \"seeds\", not a grid axis" : "the name is the "
                        + "scenario's; a grid point does not rename it");
            }
            if (!e.getValue().isArray() || e.getValue().isEmpty()) {
                throw new ScenarioException(file, where, "a non-empty list of values");
            }
            Set<JsonNode> seen = new HashSet<>();
            List<JsonNode> values = new ArrayList<>();
            for (JsonNode v : e.getValue()) {
                if (!seen.add(v)) {
                    throw new ScenarioException(file, where, "value " + v + " is listed twice");
                }
                values.add(v);
            }
            axes.add(new Sweep.Axis(field, values));
        }
        return axes;
    }

    private static List<Long> seeds(Path file, JsonNode seeds, long scenarioSeed)
            throws ScenarioException {
        List<Long> out = new ArrayList<>();
        if (seeds == null) {
            out.add(scenarioSeed);
        } else if (seeds.isArray() && !seeds.isEmpty()) {
            for (JsonNode s : seeds) {
                if (!s.canConvertToLong() || !s.isIntegralNumber()) {
                    throw new ScenarioException(file, "seeds", "whole numbers, was " + s);
                }
                if (out.contains(s.asLong())) {
                    throw new ScenarioException(file, "seeds", "seed " + s + " is listed twice");
                }
                out.add(s.asLong());
            }
        } else if (seeds.isObject() && seeds.path("count").isIntegralNumber()) {
            for (Iterator<String> it = seeds.fieldNames(); it.hasNext();) {
                String k = it.next();
                if (!k.equals("first") && !k.equals("count")) {
                    throw new ScenarioException(file, "seeds." + k, "unknown field (known: "
                            + "first, count)");
                }
            }
            long first = seeds.path("first").isMissingNode() ? 1 : seeds.path("first")
                    .asLong();
            if (!seeds.path("first").isMissingNode() && !seeds.get("first")
                    .isIntegralNumber()) {
                throw new ScenarioException(file, "seeds.first", "a whole number");
            }
            long count = seeds.get("count").asLong();
            if (count < 1 || count > MAX_RUNS) {
                throw new ScenarioException(file, "seeds.count", "must be within 1-" + MAX_RUNS
                        + ", was " + count);
            }
            for (long s = 0; s < count; s++) {
                out.add(first + s);
            }
        } else {
            throw new ScenarioException(file, "seeds", "a list of seeds ([1, 2, 3]) or "
                    + "{\"first\": 1, \"count\": 12}");
        }
        return out;
    }

    /** Builds every grid point from axis {@code k} on, the first axis varying slowest. */
    private static void point(Path file, Path scenarioFile, ObjectNode base,
            List<Sweep.Axis> axes, int k, List<JsonNode> chosen, List<Sweep.Point> out)
            throws ScenarioException {
        if (k == axes.size()) {
            out.add(build(file, scenarioFile, base, axes, chosen));
            return;
        }
        for (JsonNode v : axes.get(k).values()) {
            chosen.add(v);
            point(file, scenarioFile, base, axes, k + 1, chosen, out);
            chosen.remove(chosen.size() - 1);
        }
    }

    private static Sweep.Point build(Path file, Path scenarioFile, ObjectNode base,
            List<Sweep.Axis> axes, List<JsonNode> values) throws ScenarioException {
        ObjectNode s = base.deepCopy();
        List<String> id = new ArrayList<>();
        for (int i = 0; i < axes.size(); i++) {
            Sweep.Axis a = axes.get(i);
            JsonNode v = values.get(i);
            set(file, s, a.field(), v);
            String text = v.isValueNode() ? v.asText() : "";
            id.add(PLAIN_VALUE.matcher(text).matches() ? a.field() + "=" + text
                    : a.field() + "#" + (a.values().indexOf(v) + 1));
        }
        String pointId = id.isEmpty() ? "base" : String.join(",", id);
        try {
            Scenario scenario = ScenarioLoader.parse(scenarioFile, JSON.writeValueAsString(s));
            return new Sweep.Point(pointId, values, scenario);
        } catch (ScenarioException e) {
            throw new ScenarioException(file, "grid", "point " + pointId + ": " + e.getMessage());
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("a scenario tree cannot be written", e);
        }
    }

    /** Sets the dotted {@code field} of scenario {@code s} to {@code value}. */
    private static void set(Path file, ObjectNode s, String field, JsonNode value)
            throws ScenarioException {
        String[] parts = field.split("\\.");
        JsonNode at = s;
        for (int i = 0; i < parts.length - 1; i++) {
            JsonNode next = child(at, parts[i]);
            if (next == null || next.isNull()) {
                if (!at.isObject() || parts[i + 1].matches("[0-9]+")) {
                    throw missing(file, field, parts, i);
                }
                next = ((ObjectNode) at).putObject(parts[i]);
            }
            if (!next.isContainerNode()) {
                throw new ScenarioException(file, "grid." + field, "the scenario's "
                        + String.join(".", java.util.Arrays.copyOf(parts, i + 1))
                        + " is not an object or a list");
            }
            at = next;
        }
        String last = parts[parts.length - 1];
        if (at.isObject()) {
            ((ObjectNode) at).set(last, value.deepCopy());
        } else if (at.isArray() && last.matches("[0-9]+")
                && Integer.parseInt(last) < at.size()) {
            ((ArrayNode) at).set(Integer.parseInt(last), value.deepCopy());
        } else {
            throw missing(file, field, parts, parts.length - 1);
        }
    }

    private static JsonNode child(JsonNode at, String part) {
        if (at.isArray()) {
            return part.matches("[0-9]+") && Integer.parseInt(part) < at.size()
                    ? at.get(Integer.parseInt(part)) : null;
        }
        return at.get(part);
    }

    private static ScenarioException missing(Path file, String field, String[] parts, int i) {
        return new ScenarioException(file, "grid." + field, "the scenario has no "
                + String.join(".", java.util.Arrays.copyOf(parts, i + 1)) + " to set");
    }

    private static String text(Path file, JsonNode root, String key, String fallback)
            throws ScenarioException {
        JsonNode v = root.get(key);
        if (v == null) {
            return fallback;
        }
        if (!v.isTextual()) {
            throw new ScenarioException(file, key, "must be a string");
        }
        return v.asText();
    }

    private static byte[] read(Path path, Path named, String field) throws ScenarioException {
        try {
            return Files.readAllBytes(path);
        } catch (NoSuchFileException e) {
            throw new ScenarioException(named, field, "no such file" + (field.isEmpty() ? ""
                    : ": " + path));
        } catch (IOException e) {
            throw new ScenarioException(named, field, "cannot read " + path + ": "
                    + e.getMessage());
        }
    }

    private static String stem(Path file) {
        String n = file.getFileName().toString();
        return n.endsWith(".json") ? n.substring(0, n.length() - 5) : n;
    }

    private static String fingerprint(byte[] sweep, byte[] scenario) {
        try {
            MessageDigest sha = MessageDigest.getInstance("SHA-256");
            sha.update(sweep);
            sha.update((byte) 0);
            sha.update(scenario);
            return java.util.HexFormat.of().formatHex(sha.digest()).substring(0, 16);
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("SHA-256 is missing from this JDK", e);
        }
    }
}
