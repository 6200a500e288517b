package org.mbcap.mission;

import java.math.BigDecimal;
import java.util.OptionalDouble;
import java.util.OptionalInt;
import java.util.regex.Pattern;

/**
 * Parses and formats the numbers of the text formats (QGC WPL, KML coordinates) strictly and so
 * that formatting then parsing gives back the same {@code double}.
 */
final class NumberText {

    // Plain decimals only: Double.parseDouble would also take "NaN", "Infinity", "0x1p3" or "1d",
    // which no mission tool writes and which must not slip into a mission.
    private static final Pattern DECIMAL =
            Pattern.compile("[+-]?(?:\\d+(?:\\.\\d*)?|\\.\\d+)(?:[eE][+-]?\\d{1,4})?");
    private static final Pattern INTEGER = Pattern.compile("[+-]?\\d{1,9}");
    private static final double LARGEST_EXACT_LONG = 1e15;

    private NumberText() {
    }

    /** Parses a finite decimal number, or returns empty for anything else (NaN and overflow). */
    static OptionalDouble decimal(String text) {
        if (!DECIMAL.matcher(text).matches()) {
            return OptionalDouble.empty();
        }
        double value = Double.parseDouble(text);
        return Double.isFinite(value) ? OptionalDouble.of(value) : OptionalDouble.empty();
    }

    /** Parses an integer of at most 9 digits, or returns empty for anything else. */
    static OptionalInt integer(String text) {
        return INTEGER.matcher(text).matches()
                ? OptionalInt.of(Integer.parseInt(text)) : OptionalInt.empty();
    }

    /**
     * Formats a finite value without exponent, as an integer when it is one, so that
     * {@link #decimal} gives back exactly {@code value} (negative zero included).
     */
    static String format(double value) {
        if (value == 0) {
            return 1 / value < 0 ? "-0" : "0";
        }
        if (value == Math.rint(value) && Math.abs(value) < LARGEST_EXACT_LONG) {
            return Long.toString((long) value);
        }
        // BigDecimal.valueOf uses Double.toString, whose digits parse back to the same double.
        return BigDecimal.valueOf(value).stripTrailingZeros().toPlainString();
    }
}
