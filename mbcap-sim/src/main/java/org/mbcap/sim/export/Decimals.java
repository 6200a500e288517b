package org.mbcap.sim.export;

import java.util.Locale;

/** Formats numbers for the exports, always with {@link Locale#ROOT} (a dot, no grouping). */
final class Decimals {

    private Decimals() {
    }

    private static final long[] POWERS = {1L, 10L, 100L, 1_000L, 10_000L, 100_000L,
        1_000_000L, 10_000_000L, 100_000_000L, 1_000_000_000L};

    /**
     * Formats {@code v} with exactly {@code digits} decimals, rounding half away from zero;
     * negative zero prints as zero. Exports write millions of numbers, so values below 10^9
     * take an integer fast path instead of {@link String#format}.
     */
    static String fixed(double v, int digits) {
        if (digits >= 0 && digits < POWERS.length && Math.abs(v) < 1e9) {
            long scale = POWERS[digits];
            long units = Math.round(Math.abs(v) * scale);
            StringBuilder s = new StringBuilder(24);
            if (v < 0 && units != 0) {
                s.append('-');
            }
            s.append(units / scale);
            if (digits > 0) {
                String fraction = Long.toString(units % scale);
                s.append('.');
                for (int i = fraction.length(); i < digits; i++) {
                    s.append('0');
                }
                s.append(fraction);
            }
            return s.toString();
        }
        String s = String.format(Locale.ROOT, "%." + digits + "f", v);
        return isNegativeZero(s) ? s.substring(1) : s;
    }

    /**
     * Formats {@code v} rounded to {@code digits} decimals without trailing zeros ("12.5", "3"),
     * never in scientific notation; for compact SVG and JSON numbers.
     */
    static String trimmed(double v, int digits) {
        String s = fixed(v, digits);
        if (s.indexOf('.') >= 0) {
            int end = s.length();
            while (s.charAt(end - 1) == '0') {
                end--;
            }
            if (s.charAt(end - 1) == '.') {
                end--;
            }
            s = s.substring(0, end);
        }
        return s.equals("-0") ? "0" : s;
    }

    private static boolean isNegativeZero(String s) {
        if (!s.startsWith("-")) {
            return false;
        }
        for (int i = 1; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c != '0' && c != '.') {
                return false;
            }
        }
        return true;
    }
}
