package org.mbcap.sim.study;

import java.util.Objects;
import java.util.regex.Pattern;

/**
 * One run of a study: a stable id, what it flies (one line for {@code --list}), and how to fly
 * it into a result.
 *
 * @param id unique within the study's record scope; letters, digits and {@code . _ = , + # ~ -}
 *     (it names the record file), at most 200 characters
 * @param description what it flies, one line
 * @param flight flies the run; called once, on any thread
 */
public record StudyRun(String id, String description, Flight flight) {

    private static final Pattern ID = Pattern.compile("[A-Za-z0-9][A-Za-z0-9._=,+#~-]{0,199}");

    /** Checks the id. */
    public StudyRun {
        if (id == null || !ID.matcher(id).matches()) {
            throw new IllegalArgumentException("a run id is letters, digits and ._=,+#~- (at "
                    + "most 200): " + id);
        }
        Objects.requireNonNull(description, "description");
        Objects.requireNonNull(flight, "flight");
    }

    /** Flies a run. */
    @FunctionalInterface
    public interface Flight {
        /** Flies the run and returns what its study keeps of it. */
        Flown fly() throws Exception;
    }
}
