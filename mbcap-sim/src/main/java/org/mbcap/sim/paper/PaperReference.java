package org.mbcap.sim.paper;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;

/**
 * The numbers the paper publishes (docs/paper/paper-results.json, inside the jar), for the
 * side-by-side tables.
 */
final class PaperReference {

    private final JsonNode root;

    private PaperReference(JsonNode root) {
        this.root = root;
    }

    /** Loads the reference numbers shipped in the jar. */
    static PaperReference load() {
        try (InputStream in = PaperReference.class.getResourceAsStream("paper-results.json")) {
            if (in == null) {
                throw new IllegalStateException("paper-results.json is missing from the jar");
            }
            return new PaperReference(new ObjectMapper().readTree(in));
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read paper-results.json", e);
        }
    }

    /** Returns the rows of table {@code key} (e.g. "table1_flight_time_overhead"). */
    JsonNode rows(String key) {
        return root.get(key).get("rows");
    }

    /** Returns claim {@code key}. */
    JsonNode claim(String key) {
        return root.get("claims").get(key);
    }

    /** Parses "m:ss" (or a plain number of seconds) into seconds. */
    static double seconds(JsonNode value) {
        if (value == null || value.isNull()) {
            return Double.NaN;
        }
        if (value.isNumber()) {
            return value.asDouble();
        }
        String[] parts = value.asText().split(":");
        double s = 0;
        for (String p : parts) {
            s = s * 60 + Double.parseDouble(p);
        }
        return s;
    }

    /**
     * Returns the flight times of table 1 for scenario {@code scenario}, UAV {@code uav} and
     * protocol "mbcap-i" or "mbcap-e": {on, off, delta} in seconds.
     */
    double[] table1(int scenario, int uav, String protocol) {
        int base = protocol.equals("mbcap-i") ? 2 : 5;
        for (JsonNode r : rows("table1_flight_time_overhead")) {
            if (r.get(0).asInt() == scenario && r.get(1).asInt() == uav) {
                return new double[] {seconds(r.get(base)), seconds(r.get(base + 1)),
                    seconds(r.get(base + 2))};
            }
        }
        throw new IllegalArgumentException("no table 1 row for " + scenario + "/" + uav);
    }
}
