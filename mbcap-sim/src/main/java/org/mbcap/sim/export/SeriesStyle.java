package org.mbcap.sim.export;

/** How a chart series is drawn. */
public enum SeriesStyle {
    /** A solid line through the points. */
    LINE,
    /** A dashed line through the points, for references and baselines. */
    DASHED_LINE,
    /** A symbol at each point, no line (a scatter plot). */
    MARKERS,
    /** A solid line with a symbol at each point. */
    LINE_AND_MARKERS;

    boolean hasLine() {
        return this != MARKERS;
    }

    boolean hasMarkers() {
        return this == MARKERS || this == LINE_AND_MARKERS;
    }
}
