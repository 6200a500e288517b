package org.mbcap.sim.export;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * A line or scatter chart as a standalone SVG, for the paper's figures: title, axis labels with
 * units, linear axes with nice ticks ({@link NiceScale}), named series in the Okabe-Ito
 * colour-blind-safe colours with a distinct symbol each, and a legend under the title. The SVG
 * has a viewBox, so it scales; it needs no fonts, scripts or styles from outside.
 *
 * <pre>{@code
 * String svg = SvgPlot.builder("Prediction error")
 *         .xAxis("Horizon", "s").yAxis("Error", "m").yFromZero()
 *         .series("MBCAP-e", SeriesStyle.LINE_AND_MARKERS, points)
 *         .build().toSvg();
 * }</pre>
 */
public final class SvgPlot {

    private static final double CHAR_WIDTH = 7.0;
    private static final double LEGEND_ROW = 18;
    private static final String INK = "#1F2933";
    private static final String MUTED = "#52606D";
    private static final String GRID = "#E4E7EB";
    private static final String AXIS = "#9AA5B1";

    private final String title;
    private final String xLabel;
    private final String yLabel;
    private final int width;
    private final int height;
    private final boolean yFromZero;
    private final List<PlotSeries> series;

    private SvgPlot(Builder b) {
        title = b.title;
        xLabel = axisLabel(b.xName, b.xUnit);
        yLabel = axisLabel(b.yName, b.yUnit);
        width = b.width;
        height = b.height;
        yFromZero = b.yFromZero;
        series = List.copyOf(b.series);
    }

    /** Starts a chart titled {@code title}, 640 x 400 by default. */
    public static Builder builder(String title) {
        return new Builder(title);
    }

    /** Returns the title. */
    public String title() {
        return title;
    }

    /** Returns the series, in drawing and legend order. */
    public List<PlotSeries> series() {
        return series;
    }

    /** Renders the chart as one {@code <svg>} element. */
    public String toSvg() {
        double xMin = Double.POSITIVE_INFINITY;
        double xMax = Double.NEGATIVE_INFINITY;
        double yMin = yFromZero ? 0 : Double.POSITIVE_INFINITY;
        double yMax = yFromZero ? 0 : Double.NEGATIVE_INFINITY;
        for (PlotSeries s : series) {
            for (PlotPoint p : s.points()) {
                if (p.isFinite()) {
                    xMin = Math.min(xMin, p.x());
                    xMax = Math.max(xMax, p.x());
                    yMin = Math.min(yMin, p.y());
                    yMax = Math.max(yMax, p.y());
                }
            }
        }
        if (xMin > xMax) {
            xMin = 0;
            xMax = 1;
        }
        if (yMin > yMax) {
            yMin = 0;
            yMax = 1;
        }
        NiceScale xs = NiceScale.covering(xMin, xMax, 7);
        NiceScale ys = NiceScale.covering(yMin, yMax, 6);
        Frame f = frame(ys);
        SvgMarkup svg = new SvgMarkup(4096);
        svg.openSvg(width, height, "plot", title).newline();
        svg.title(title).newline();
        svg.leaf("rect", "width", "100%", "height", "100%", "fill", "#FFFFFF");
        svg.text("text", title, "x", SvgMarkup.num(width / 2.0), "y", "22",
                "text-anchor", "middle", "font-size", "15", "font-weight", "600", "fill", INK)
                .newline();
        legend(svg, f);
        axes(svg, f, xs, ys);
        for (int i = 0; i < series.size(); i++) {
            drawSeries(svg, f, xs, ys, series.get(i), i);
        }
        return svg.close("svg").newline().toString();
    }

    /** The plot area in SVG units. */
    private record Frame(double left, double top, double right, double bottom, int legendRows) {
        double x(NiceScale s, double v) {
            return left + (v - s.min()) / (s.max() - s.min()) * (right - left);
        }

        double y(NiceScale s, double v) {
            return bottom - (v - s.min()) / (s.max() - s.min()) * (bottom - top);
        }
    }

    private Frame frame(NiceScale ys) {
        int longest = 1;
        for (double t : ys.ticks()) {
            longest = Math.max(longest, ys.label(t).length());
        }
        double left = (yLabel.isEmpty() ? 12 : 30) + longest * CHAR_WIDTH + 8;
        double right = width - 18;
        int rows = legendRows(left, right);
        double top = rows == 0 ? 40 : 36 + rows * LEGEND_ROW + 8;
        double bottom = height - (xLabel.isEmpty() ? 28 : 46);
        return new Frame(left, top, right, bottom, rows);
    }

    private int legendRows(double left, double right) {
        if (series.isEmpty()) {
            return 0;
        }
        int rows = 1;
        double x = left;
        for (PlotSeries s : series) {
            double w = legendItemWidth(s);
            if (x + w > right && x > left) {
                rows++;
                x = left;
            }
            x += w;
        }
        return rows;
    }

    private static double legendItemWidth(PlotSeries s) {
        return 30 + s.name().length() * CHAR_WIDTH + 18;
    }

    private void legend(SvgMarkup svg, Frame f) {
        double x = f.left();
        double y = 36;
        svg.open("g", "class", "legend", "font-size", "12", "fill", INK);
        for (int i = 0; i < series.size(); i++) {
            PlotSeries s = series.get(i);
            double w = legendItemWidth(s);
            if (x + w > f.right() && x > f.left()) {
                x = f.left();
                y += LEGEND_ROW;
            }
            String colour = Palette.series(i);
            svg.open("g", "class", "legend-item");
            if (s.style().hasLine()) {
                svg.leaf("line", "x1", SvgMarkup.num(x), "y1", SvgMarkup.num(y),
                        "x2", SvgMarkup.num(x + 24), "y2", SvgMarkup.num(y), "stroke", colour,
                        "stroke-width", "2", "stroke-dasharray", dash(s.style()));
            }
            if (s.style().hasMarkers()) {
                symbol(svg, i, x + 12, y, colour);
            }
            svg.text("text", s.name(), "x", SvgMarkup.num(x + 30), "y", SvgMarkup.num(y),
                    "dy", "0.35em");
            svg.close("g");
            x += w;
        }
        svg.close("g").newline();
    }

    private void axes(SvgMarkup svg, Frame f, NiceScale xs, NiceScale ys) {
        svg.open("g", "class", "grid", "stroke", GRID, "stroke-width", "1",
                "shape-rendering", "crispEdges");
        for (double t : ys.ticks()) {
            String y = SvgMarkup.num(f.y(ys, t));
            svg.leaf("line", "x1", SvgMarkup.num(f.left()), "x2", SvgMarkup.num(f.right()),
                    "y1", y, "y2", y);
        }
        for (double t : xs.ticks()) {
            String x = SvgMarkup.num(f.x(xs, t));
            svg.leaf("line", "x1", x, "x2", x, "y1", SvgMarkup.num(f.top()),
                    "y2", SvgMarkup.num(f.bottom()));
        }
        svg.close("g").newline();
        svg.leaf("path", "class", "axis", "fill", "none", "stroke", AXIS,
                "shape-rendering", "crispEdges", "d", "M" + SvgMarkup.num(f.left()) + " "
                        + SvgMarkup.num(f.top()) + "V" + SvgMarkup.num(f.bottom()) + "H"
                        + SvgMarkup.num(f.right()));
        svg.open("g", "class", "ticks", "font-size", "11", "fill", MUTED);
        for (double t : ys.ticks()) {
            svg.text("text", ys.label(t), "x", SvgMarkup.num(f.left() - 6),
                    "y", SvgMarkup.num(f.y(ys, t)), "dy", "0.35em", "text-anchor", "end");
        }
        for (double t : xs.ticks()) {
            svg.text("text", xs.label(t), "x", SvgMarkup.num(f.x(xs, t)),
                    "y", SvgMarkup.num(f.bottom() + 16), "text-anchor", "middle");
        }
        svg.close("g").newline();
        double midX = (f.left() + f.right()) / 2;
        double midY = (f.top() + f.bottom()) / 2;
        if (!xLabel.isEmpty()) {
            svg.text("text", xLabel, "class", "x-label", "x", SvgMarkup.num(midX),
                    "y", SvgMarkup.num(height - 12.0), "text-anchor", "middle",
                    "font-size", "12", "fill", INK);
        }
        if (!yLabel.isEmpty()) {
            svg.text("text", yLabel, "class", "y-label", "x", "0", "y", "0",
                    "transform", "translate(16 " + SvgMarkup.num(midY) + ") rotate(-90)",
                    "text-anchor", "middle", "font-size", "12", "fill", INK);
        }
        svg.newline();
    }

    private void drawSeries(SvgMarkup svg, Frame f, NiceScale xs, NiceScale ys, PlotSeries s,
            int index) {
        String colour = Palette.series(index);
        svg.open("g", "class", "series");
        svg.title(s.name());
        if (s.style().hasLine()) {
            StringBuilder d = new StringBuilder();
            boolean pen = false;
            for (PlotPoint p : s.points()) {
                if (!p.isFinite()) {
                    pen = false;
                    continue;
                }
                d.append(pen ? 'L' : 'M').append(SvgMarkup.num(f.x(xs, p.x()))).append(' ')
                        .append(SvgMarkup.num(f.y(ys, p.y())));
                pen = true;
            }
            if (d.length() > 0) {
                svg.leaf("path", "d", d.toString(), "fill", "none", "stroke", colour,
                        "stroke-width", "2", "stroke-linejoin", "round",
                        "stroke-linecap", "round", "stroke-dasharray", dash(s.style()));
            }
        }
        if (s.style().hasMarkers()) {
            for (PlotPoint p : s.points()) {
                if (p.isFinite()) {
                    symbol(svg, index, f.x(xs, p.x()), f.y(ys, p.y()), colour);
                }
            }
        }
        svg.close("g").newline();
    }

    private static String dash(SeriesStyle style) {
        return style == SeriesStyle.DASHED_LINE ? "6 4" : "none";
    }

    /** Draws the symbol of series {@code index}: circle, square, triangle, diamond, ... */
    private static void symbol(SvgMarkup svg, int index, double x, double y, String colour) {
        double r = 3.6;
        String cx = SvgMarkup.num(x);
        String cy = SvgMarkup.num(y);
        String[] paint = {"fill", colour, "stroke", "#FFFFFF", "stroke-width", "1"};
        switch (index % 5) {
            case 0 -> svg.leaf("circle", concat(new String[] {"class", "mark", "cx", cx,
                "cy", cy, "r", SvgMarkup.num(r)}, paint));
            case 1 -> svg.leaf("rect", concat(new String[] {"class", "mark",
                "x", SvgMarkup.num(x - r * 0.9), "y", SvgMarkup.num(y - r * 0.9),
                "width", SvgMarkup.num(r * 1.8), "height", SvgMarkup.num(r * 1.8)}, paint));
            case 2 -> svg.leaf("path", concat(new String[] {"class", "mark",
                "d", polygon(x, y, r * 1.25, 3, -90)}, paint));
            case 3 -> svg.leaf("path", concat(new String[] {"class", "mark",
                "d", polygon(x, y, r * 1.25, 4, -90)}, paint));
            default -> svg.leaf("path", concat(new String[] {"class", "mark",
                "d", polygon(x, y, r * 1.25, 3, 90)}, paint));
        }
    }

    /** Returns the path of a regular polygon around (x, y), first vertex at {@code startDeg}. */
    static String polygon(double x, double y, double r, int sides, double startDeg) {
        StringBuilder d = new StringBuilder();
        for (int i = 0; i < sides; i++) {
            double a = Math.toRadians(startDeg + 360.0 * i / sides);
            d.append(i == 0 ? 'M' : 'L').append(SvgMarkup.num(x + r * Math.cos(a))).append(' ')
                    .append(SvgMarkup.num(y + r * Math.sin(a)));
        }
        return d.append('Z').toString();
    }

    private static String[] concat(String[] a, String[] b) {
        String[] out = new String[a.length + b.length];
        System.arraycopy(a, 0, out, 0, a.length);
        System.arraycopy(b, 0, out, a.length, b.length);
        return out;
    }

    private static String axisLabel(String name, String unit) {
        return unit.isEmpty() ? name : name + " (" + unit + ")";
    }

    /** Collects the parts of an {@link SvgPlot}. */
    public static final class Builder {
        private final String title;
        private String xName = "";
        private String xUnit = "";
        private String yName = "";
        private String yUnit = "";
        private int width = 640;
        private int height = 400;
        private boolean yFromZero;
        private final List<PlotSeries> series = new ArrayList<>();

        private Builder(String title) {
            this.title = Objects.requireNonNull(title, "title");
        }

        /** Sets the x axis label and its unit ("" for none), shown as "label (unit)". */
        public Builder xAxis(String label, String unit) {
            xName = Objects.requireNonNull(label, "label");
            xUnit = Objects.requireNonNull(unit, "unit");
            return this;
        }

        /** Sets the y axis label and its unit ("" for none), shown as "label (unit)". */
        public Builder yAxis(String label, String unit) {
            yName = Objects.requireNonNull(label, "label");
            yUnit = Objects.requireNonNull(unit, "unit");
            return this;
        }

        /** Sets the size in SVG units (CSS pixels when shown unscaled); at least 200 x 150. */
        public Builder size(int newWidth, int newHeight) {
            if (newWidth < 200 || newHeight < 150) {
                throw new IllegalArgumentException("plot too small: " + newWidth + " x "
                        + newHeight);
            }
            width = newWidth;
            height = newHeight;
            return this;
        }

        /** Makes the y axis include 0, as errors, counts and shares usually should. */
        public Builder yFromZero() {
            yFromZero = true;
            return this;
        }

        /** Adds a series; colours and symbols follow the order of the calls. */
        public Builder series(String name, SeriesStyle style, List<PlotPoint> points) {
            series.add(new PlotSeries(name, style, points));
            return this;
        }

        /** Returns the chart. */
        public SvgPlot build() {
            return new SvgPlot(this);
        }
    }
}
