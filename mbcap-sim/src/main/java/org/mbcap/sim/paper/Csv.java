package org.mbcap.sim.paper;

import java.util.List;
import java.util.Locale;

/** Builds small CSV files: a header and rows of numbers or words, numbers in Locale.ROOT. */
public final class Csv {

    private final StringBuilder out = new StringBuilder();

    /** Starts a CSV with its header line. */
    public Csv(String header) {
        out.append(header).append('\n');
    }

    /** Appends one row; doubles get up to 3 decimals, NaN an empty field. */
    public Csv row(Object... cells) {
        for (int i = 0; i < cells.length; i++) {
            if (i > 0) {
                out.append(',');
            }
            out.append(cell(cells[i]));
        }
        out.append('\n');
        return this;
    }

    /** Appends the rows. */
    Csv rows(List<Object[]> rows) {
        rows.forEach(this::row);
        return this;
    }

    @Override
    public String toString() {
        return out.toString();
    }

    /** Formats one cell as {@link #row} does. */
    public static String cell(Object v) {
        if (v instanceof Double d) {
            if (d.isNaN() || d.isInfinite()) {
                return "";
            }
            String s = String.format(Locale.ROOT, "%.3f", d);
            s = s.replaceAll("0+$", "");
            return s.endsWith(".") ? s.substring(0, s.length() - 1) : s;
        }
        return String.valueOf(v);
    }
}
