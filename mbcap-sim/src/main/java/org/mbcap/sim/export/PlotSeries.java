package org.mbcap.sim.export;

import java.util.List;
import java.util.Objects;

/**
 * A named data series of an {@link SvgPlot}.
 *
 * @param name the legend text
 * @param style line, dashed line, markers or both
 * @param points the data, drawn in list order
 */
public record PlotSeries(String name, SeriesStyle style, List<PlotPoint> points) {

    /** Copies the points. */
    public PlotSeries {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(style, "style");
        points = List.copyOf(points);
    }
}
