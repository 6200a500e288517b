package org.mbcap.sim.paper;

import java.util.List;
import java.util.Locale;

/** Builds the Markdown of a section: paragraphs and pipe tables. */
public final class Markdown {

    private final StringBuilder out = new StringBuilder();

    /** Appends a paragraph. */
    public Markdown paragraph(String text) {
        out.append(text).append("\n\n");
        return this;
    }

    /** Appends a bullet list. */
    public Markdown bullets(List<String> items) {
        for (String i : items) {
            out.append("- ").append(i).append('\n');
        }
        out.append('\n');
        return this;
    }

    /** Appends a table; cells are written as given. */
    public Markdown table(List<String> header, List<List<String>> rows) {
        out.append('|');
        header.forEach(h -> out.append(' ').append(h).append(" |"));
        out.append("\n|");
        header.forEach(h -> out.append("---|"));
        out.append('\n');
        for (List<String> r : rows) {
            out.append('|');
            r.forEach(c -> out.append(' ').append(c).append(" |"));
            out.append('\n');
        }
        out.append('\n');
        return this;
    }

    /** Appends an image reference to an SVG written next to paper.md. */
    public Markdown figure(String file, String caption) {
        out.append("![").append(caption).append("](").append(file).append(")\n\n");
        return this;
    }

    @Override
    public String toString() {
        return out.toString();
    }

    /** Formats seconds as "m:ss" like the paper's tables (rounded to the second). */
    public static String minSec(double seconds) {
        if (Double.isNaN(seconds)) {
            return "-";
        }
        long s = Math.round(seconds);
        return String.format(Locale.ROOT, "%d:%02d", s / 60, s % 60);
    }

    /** Formats a number with {@code decimals} decimals, or "-" for NaN. */
    public static String num(double v, int decimals) {
        return Double.isNaN(v) ? "-" : String.format(Locale.ROOT, "%." + decimals + "f", v);
    }
}
