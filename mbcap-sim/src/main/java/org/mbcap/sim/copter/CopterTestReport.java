package org.mbcap.sim.copter;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.mbcap.sim.export.PlotPoint;
import org.mbcap.sim.export.SeriesStyle;
import org.mbcap.sim.export.SvgPlot;

/**
 * Writes {@link CopterTest} rows: a CSV, a fixed-width table for the terminal, a Markdown
 * table, and SVG figures (every row's ratio to the measured figure, and the stop distances
 * against speed).
 */
public final class CopterTestReport {

    /** The CSV header. */
    public static final String HEADER = "profile,data_set,manoeuvre,quantity,unit,ours,"
            + "measured_mean,measured_min,measured_max,runs,error_pct,verdict";

    private CopterTestReport() {
    }

    /** Returns the rows as CSV, one line a row after the header, '\n' line ends. */
    public static String csv(VehicleProfile profile, List<CopterTest.Row> rows) {
        StringBuilder sb = new StringBuilder(HEADER).append('\n');
        for (CopterTest.Row r : rows) {
            sb.append(profile.name()).append(',').append(r.dataSet()).append(',')
                    .append(quote(r.manoeuvre())).append(',').append(quote(r.quantity()))
                    .append(',').append(r.unit()).append(',').append(num(r.ours()));
            if (r.measured().isPresent()) {
                MeasuredArduCopter.Figure m = r.measured().get();
                sb.append(',').append(num(m.mean())).append(',').append(num(m.min()))
                        .append(',').append(num(m.max())).append(',').append(m.n())
                        .append(',').append(String.format(Locale.ROOT, "%.1f",
                                100 * r.relativeError()));
            } else {
                sb.append(",,,,0,");
            }
            sb.append(',').append(verdictText(r.verdict())).append('\n');
        }
        return sb.toString();
    }

    /** Returns a fixed-width table of the rows for the terminal. */
    public static String table(List<CopterTest.Row> rows) {
        StringBuilder sb = new StringBuilder();
        sb.append(String.format(Locale.ROOT, "%-12s %-32s %-31s %9s %9s %7s  %s%n", "data set",
                "manoeuvre", "quantity", "ours", "measured", "error", "verdict"));
        for (CopterTest.Row r : rows) {
            sb.append(String.format(Locale.ROOT, "%-12s %-32s %-31s %9s %9s %7s  %s%n",
                    r.dataSet(), r.manoeuvre(), r.quantity() + " (" + r.unit() + ")",
                    num(r.ours()), r.measured().map(m -> num(m.mean())).orElse("-"),
                    r.measured().isPresent() ? String.format(Locale.ROOT, "%+.1f%%",
                            100 * r.relativeError()) : "", verdictText(r.verdict())));
        }
        return sb.toString();
    }

    /** Returns a Markdown table of the rows. */
    public static String markdown(List<CopterTest.Row> rows) {
        StringBuilder sb = new StringBuilder("| data set | manoeuvre | quantity | ours | measured "
                + "(runs: min-max) | error | verdict |\n|---|---|---|---|---|---|---|\n");
        for (CopterTest.Row r : rows) {
            sb.append("| ").append(r.dataSet()).append(" | ").append(r.manoeuvre()).append(" | ")
                    .append(r.quantity()).append(" (").append(r.unit()).append(") | ")
                    .append(num(r.ours())).append(" | ")
                    .append(r.measured().map(m -> num(m.mean()) + " (" + m.n() + ": "
                            + num(m.min()) + "-" + num(m.max()) + ")").orElse("-"))
                    .append(" | ").append(r.measured().isPresent() ? String.format(Locale.ROOT,
                            "%+.1f %%", 100 * r.relativeError()) : "")
                    .append(" | ").append(verdictText(r.verdict())).append(" |\n");
        }
        return sb.toString();
    }

    /** Returns how many rows have each verdict, as a sentence. */
    public static String summary(VehicleProfile profile, List<CopterTest.Row> rows) {
        long within = rows.stream().filter(r -> r.verdict() == CopterTest.Verdict.WITHIN).count();
        long runs = rows.stream().filter(r -> r.verdict() == CopterTest.Verdict.WITHIN_RUNS)
                .count();
        long off = rows.stream().filter(r -> r.verdict() == CopterTest.Verdict.OFF).count();
        long none = rows.stream().filter(r -> r.verdict() == CopterTest.Verdict.NO_FIGURE)
                .count();
        return String.format(Locale.ROOT, "%s: %d rows with a measured figure: %d within %.0f %%, "
                + "%d further off but inside the measured runs' range, %d off; %d without a "
                + "figure.", profile.name(), rows.size() - none, within,
                100 * CopterTest.TOLERANCE, runs, off, none);
    }

    /**
     * Returns an SVG of every row's ratio of ours to the measured mean, with the tolerance
     * band drawn as lines.
     */
    public static String ratioSvg(VehicleProfile profile, List<CopterTest.Row> rows) {
        List<PlotPoint> within = new ArrayList<>();
        List<PlotPoint> other = new ArrayList<>();
        int i = 0;
        for (CopterTest.Row r : rows) {
            if (r.measured().isEmpty()) {
                continue;
            }
            i++;
            double ratio = r.ours() / r.measured().get().mean();
            if (!Double.isFinite(ratio)) {
                continue;
            }
            (r.verdict() == CopterTest.Verdict.WITHIN ? within : other)
                    .add(new PlotPoint(i, Math.max(0, Math.min(2, ratio))));
        }
        List<PlotPoint> upper = List.of(new PlotPoint(0, 1 + CopterTest.TOLERANCE),
                new PlotPoint(i + 1, 1 + CopterTest.TOLERANCE));
        List<PlotPoint> lower = List.of(new PlotPoint(0, 1 - CopterTest.TOLERANCE),
                new PlotPoint(i + 1, 1 - CopterTest.TOLERANCE));
        SvgPlot.Builder b = SvgPlot.builder("copter-test " + profile.name()
                + ": ours / measured, every row").xAxis("Row (in the order of the CSV)", "")
                .yAxis("Ours / measured", "").yFromZero()
                .series("within 15 %", SeriesStyle.MARKERS, within);
        if (!other.isEmpty()) {
            b.series("outside 15 %", SeriesStyle.MARKERS, other);
        }
        return b.series("+15 %", SeriesStyle.LINE, upper)
                .series("-15 %", SeriesStyle.LINE, lower).build().toSvg();
    }

    /** Returns an SVG of the stop distances against speed, ours as lines, measured as marks. */
    public static String stopsSvg(VehicleProfile profile, List<CopterTest.Row> rows) {
        SvgPlot.Builder b = SvgPlot.builder("copter-test " + profile.name()
                + ": stop distance against speed").xAxis("Speed at the command", "m/s")
                .yAxis("Stop distance (command to < 0.3 m/s)", "m").yFromZero();
        for (String mode : List.of("BRAKE", "LOITER")) {
            for (String set : List.of("3.5.7", "4.7", "4.7-angle45")) {
                List<PlotPoint> ours = new ArrayList<>();
                List<PlotPoint> measured = new ArrayList<>();
                for (CopterTest.Row r : rows) {
                    if (!r.dataSet().equals(set) || !r.manoeuvre().startsWith(mode + " from ")
                            || !r.quantity().equals("stop distance")) {
                        continue;
                    }
                    double v = Double.parseDouble(r.manoeuvre().substring(mode.length() + 6,
                            r.manoeuvre().indexOf(" m/s")));
                    if (Double.isFinite(r.ours())) {
                        ours.add(new PlotPoint(v, r.ours()));
                    }
                    r.measured().ifPresent(m -> measured.add(new PlotPoint(v, m.mean())));
                }
                if (!ours.isEmpty()) {
                    b.series(mode + " ours (" + set + " settings)", SeriesStyle.LINE, ours);
                }
                if (!measured.isEmpty()) {
                    b.series(mode + " ArduCopter " + set, SeriesStyle.MARKERS, measured);
                }
            }
        }
        return b.build().toSvg();
    }

    private static String verdictText(CopterTest.Verdict v) {
        return switch (v) {
            case WITHIN -> "within 15 %";
            case WITHIN_RUNS -> "within 15 % of the runs' range (runs spread > 15 %)";
            case OFF -> "OFF";
            case NO_FIGURE -> "no measured figure";
        };
    }

    private static String num(double v) {
        if (!Double.isFinite(v)) {
            return "-";
        }
        return String.format(Locale.ROOT, "%.2f", v);
    }

    private static String quote(String s) {
        return s.contains(",") ? "\"" + s.replace("\"", "\"\"") + "\"" : s;
    }
}
