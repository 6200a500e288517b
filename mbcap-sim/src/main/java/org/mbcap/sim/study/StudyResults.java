package org.mbcap.sim.study;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

/** The result of every run of a study, by run id, read from the runs' records. */
public final class StudyResults {

    private final Map<String, JsonNode> results;
    private final long simulatedNanos;

    /**
     * Keeps the results and the simulated time of {@code records}, given in the study's run
     * order.
     */
    StudyResults(Map<String, RunRecord> records) {
        Map<String, JsonNode> r = new LinkedHashMap<>();
        long nanos = 0;
        for (Map.Entry<String, RunRecord> e : records.entrySet()) {
            r.put(e.getKey(), e.getValue().result());
            // Whole nanoseconds: the sum does not depend on the order the runs are added in.
            nanos += Math.round(e.getValue().simulatedSeconds() * 1e9);
        }
        this.results = Collections.unmodifiableMap(r);
        this.simulatedNanos = nanos;
    }

    /** Returns the result of run {@code id}. */
    public JsonNode result(String id) {
        JsonNode r = results.get(id);
        if (r == null) {
            throw new IllegalArgumentException("no result for run " + id);
        }
        return r;
    }

    /** Returns the result of run {@code id} as a {@code type} ({@link ResultJson}). */
    public <T> T result(String id, Class<T> type) {
        return ResultJson.fromJson(result(id), type);
    }

    /** Returns how many runs there are. */
    public int runs() {
        return results.size();
    }

    /** Returns the simulated time of every run together [s]. */
    public double simulatedSeconds() {
        return simulatedNanos / 1e9;
    }
}
