/**
 * Output of a finished run: the files ArduSim writes (reference §8: path CSV, Google Earth
 * KMZ, NS-2/NS-3 and OMNeT++ INET BonnMotion mobility, beacon CSV and the prediction-error
 * CSVs), a GeoJSON export, SVG figures for the paper ({@link org.mbcap.sim.export.SvgPlot}) and
 * a self-contained HTML report ({@link org.mbcap.sim.export.ReportWriter}).
 *
 * <p>The inputs are plain records ({@link org.mbcap.sim.export.UavTrack}, {@link
 * org.mbcap.sim.export.BuiltBeacon}, {@link org.mbcap.sim.export.Marker}, {@link
 * org.mbcap.sim.export.Table}) that the experiment fills in from the running simulation, so
 * this package depends on no simulation state. Positions are UTM metres in the run's fixed zone
 * with {@code z} above the run's reference altitude; times are seconds since the run start.
 *
 * <p>Every writer writes UTF-8, formats numbers with {@link java.util.Locale#ROOT} and throws
 * only {@link java.io.IOException} for I/O problems (invalid arguments still fail fast with
 * {@link IllegalArgumentException}).
 */
package org.mbcap.sim.export;
