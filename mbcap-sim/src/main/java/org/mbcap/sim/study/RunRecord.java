package org.mbcap.sim.study;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.NullNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.Objects;
import java.util.Optional;

/**
 * The record of one run, one JSON line: which run of which scope, which build flew it, whether
 * it completed, its times, and what the study keeps of it.
 *
 * @param scope the study's record scope ({@link Study#recordScope()})
 * @param run the run's id
 * @param study the title of the study that flew it (for people; records are shared by scope)
 * @param build the build that flew it ({@link BuildId})
 * @param status done, or failed with {@code error}
 * @param error why the run failed, empty when done
 * @param simulatedSeconds simulated time [s]
 * @param wallSeconds wall time the run took [s]; varies, so it never reaches an output
 * @param result what the study keeps of the run; null JSON when failed
 */
public record RunRecord(String scope, String run, String study, String build, Status status,
        String error, double simulatedSeconds, double wallSeconds, JsonNode result) {

    /** Whether a run completed. */
    public enum Status {
        /** The run flew to its end; {@code result} holds what the study keeps. */
        DONE,
        /** The run threw; {@code error} says what. */
        FAILED
    }

    /** Checks the parts. */
    public RunRecord {
        Objects.requireNonNull(scope, "scope");
        Objects.requireNonNull(run, "run");
        Objects.requireNonNull(study, "study");
        Objects.requireNonNull(build, "build");
        Objects.requireNonNull(status, "status");
        Objects.requireNonNull(error, "error");
        Objects.requireNonNull(result, "result");
    }

    /** Returns the record of a run that completed. */
    static RunRecord done(String scope, String run, String study, String build, Flown flown,
            double wallSeconds) {
        return new RunRecord(scope, run, study, build, Status.DONE, "",
                flown.simulatedSeconds(), wallSeconds, flown.result());
    }

    /** Returns the record of a run that threw {@code error}. */
    static RunRecord failed(String scope, String run, String study, String build,
            String error, double wallSeconds) {
        return new RunRecord(scope, run, study, build, Status.FAILED, error, 0, wallSeconds,
                NullNode.getInstance());
    }

    /** Returns the record as one line of JSON, without the line end. */
    String toLine() {
        ObjectNode o = ResultJson.object();
        o.put("scope", scope);
        o.put("run", run);
        o.put("study", study);
        o.put("build", build);
        o.put("status", status.name().toLowerCase(java.util.Locale.ROOT));
        if (status == Status.FAILED) {
            o.put("error", error);
        }
        o.put("simulatedSeconds", simulatedSeconds);
        o.put("wallSeconds", wallSeconds);
        o.set("result", result);
        return ResultJson.line(o);
    }

    /**
     * Reads a record line; empty when it is not one (a file cut short by a crash, or written
     * by something else), so such a run counts as not recorded.
     */
    static Optional<RunRecord> parse(String line) {
        try {
            JsonNode o = ResultJson.parse(line);
            if (!o.isObject()) {
                return Optional.empty();
            }
            for (String field : new String[] {"scope", "run", "study", "build", "status"}) {
                if (!o.path(field).isTextual()) {
                    return Optional.empty();
                }
            }
            String word = o.get("status").asText();
            if (!word.equals("done") && !word.equals("failed")) {
                return Optional.empty();
            }
            Status status = word.equals("done") ? Status.DONE : Status.FAILED;
            if (!o.path("simulatedSeconds").isNumber()
                    || !o.path("wallSeconds").isNumber() || !o.has("result")
                    || status == Status.DONE && o.get("result").isNull()) {
                return Optional.empty();
            }
            return Optional.of(new RunRecord(o.get("scope").asText(), o.get("run").asText(),
                    o.get("study").asText(), o.get("build").asText(), status,
                    o.path("error").asText(""), o.get("simulatedSeconds").asDouble(),
                    o.get("wallSeconds").asDouble(), o.get("result")));
        } catch (JsonProcessingException e) {
            return Optional.empty();
        }
    }
}
