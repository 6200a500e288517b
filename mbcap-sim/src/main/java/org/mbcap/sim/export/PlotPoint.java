package org.mbcap.sim.export;

/**
 * One point of a chart series; a non-finite coordinate leaves a gap in the line.
 *
 * @param x abscissa, in the x axis' unit
 * @param y ordinate, in the y axis' unit
 */
public record PlotPoint(double x, double y) {

    /** Tells whether both coordinates are finite, so the point can be drawn. */
    public boolean isFinite() {
        return Double.isFinite(x) && Double.isFinite(y);
    }
}
