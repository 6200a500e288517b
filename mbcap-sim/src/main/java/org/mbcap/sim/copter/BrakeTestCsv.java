package org.mbcap.sim.copter;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.List;
import java.util.Locale;

/**
 * Writes {@link BrakeTest} results as CSV, one row per speed, under the header {@value
 * #HEADER}: the data of the paper's Fig. 4 (error in percent).
 */
public final class BrakeTestCsv {

    /** The header line. */
    public static final String HEADER = "speed_ms,measured_m,fit_m,error_pct";

    private BrakeTestCsv() {
    }

    /** Appends the header and one line per result to {@code out}, with '\n' line ends. */
    public static void write(List<BrakeTest.Result> results, Appendable out) {
        try {
            out.append(HEADER).append('\n');
            for (BrakeTest.Result r : results) {
                out.append(String.format(Locale.ROOT, "%.2f,%.3f,%.3f,%.2f", r.speed(),
                        r.measuredDistance(), r.fitDistance(), 100 * r.relativeError()))
                        .append('\n');
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Returns the CSV text of {@code results}. */
    public static String toCsv(List<BrakeTest.Result> results) {
        StringBuilder sb = new StringBuilder();
        write(results, sb);
        return sb.toString();
    }
}
