package org.mbcap.control;

import java.nio.charset.StandardCharsets;

/** Short UTF-8 strings on the wire: a length byte, then the bytes. */
final class WireText {

    private WireText() {
    }

    /** Returns the UTF-8 length of {@code s} [bytes]. */
    static int bytes(String s) {
        return s.getBytes(StandardCharsets.UTF_8).length;
    }

    /** Throws if {@code s} is longer than {@code max} bytes of UTF-8. */
    static void check(String field, String s, int max) {
        int n = bytes(s);
        if (n > max) {
            throw new IllegalArgumentException(field + " is " + n + " bytes of UTF-8, at most "
                    + max);
        }
    }

    /** Cuts {@code s} to at most {@code max} bytes of UTF-8, on a character boundary. */
    static String fit(String s, int max) {
        int used = 0;
        int end = 0;
        while (end < s.length()) {
            int cp = s.codePointAt(end);
            int n = new String(Character.toChars(cp)).getBytes(StandardCharsets.UTF_8).length;
            if (used + n > max) {
                break;
            }
            used += n;
            end += Character.charCount(cp);
        }
        return s.substring(0, end);
    }
}
