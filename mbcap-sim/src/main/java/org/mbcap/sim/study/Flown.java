package org.mbcap.sim.study;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.Objects;

/**
 * What a flown run gives its study: the part of the result the study keeps (JSON, so it can be
 * recorded), and the simulated time it covered.
 *
 * @param result what the study keeps of the run
 * @param simulatedSeconds simulated time of the run [s], 0 for runs that simulate no flight
 */
public record Flown(JsonNode result, double simulatedSeconds) {

    /** Checks the parts. */
    public Flown {
        Objects.requireNonNull(result, "result");
        if (!(simulatedSeconds >= 0)) {
            throw new IllegalArgumentException("simulated seconds must be >= 0: "
                    + simulatedSeconds);
        }
    }
}
