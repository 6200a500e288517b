package org.mbcap.companion;

import java.util.Locale;
import java.util.Optional;

/**
 * Checks a duration option: a number of seconds above 0 and at most a bound, so that a value
 * like {@code --timeout 1e308} is refused in one line instead of overflowing the deadline and
 * sending nothing (issue 23, item 10).
 */
final class Seconds {

    /** An hour: the longest wait for acks or status. */
    static final double HOUR = 3600;
    /** A week: the longest a watch runs unattended. */
    static final double WEEK = 7 * 24 * 3600;

    private Seconds() {
    }

    /** Returns why {@code option} {@code value} is refused, or empty if it is fine. */
    static Optional<String> check(String option, double value, double max) {
        if (!(value > 0) || value > max) {
            return Optional.of(String.format(Locale.ROOT, "%s must be more than 0 and at most "
                    + "%.0f seconds, was %s", option, max, value));
        }
        return Optional.empty();
    }
}
