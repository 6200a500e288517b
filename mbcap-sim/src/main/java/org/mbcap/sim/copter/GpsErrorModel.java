package org.mbcap.sim.copter;

/**
 * The horizontal error of the copter's position estimate, never of the true one: a bias drawn
 * once per axis, optionally drifting as a random walk, which the autopilot flies with (it steers
 * its biased estimate to where it is told, so its true path is off by the bias), plus white
 * noise on each reported sample.
 * MBCAP budgets 2.5 m for it (reference §1.1, gpsError); SITL itself runs with its noise at 0
 * (reference §7.1), which {@link #NONE} reproduces.
 *
 * @param biasStdDev standard deviation of the initial bias, per axis [m]
 * @param noiseStdDev standard deviation of the per-sample white noise, per axis [m]
 * @param driftPerSqrtSecond growth of the bias: random-walk standard deviation per √s [m/√s]
 */
public record GpsErrorModel(double biasStdDev, double noiseStdDev, double driftPerSqrtSecond) {

    /** No error: telemetry reports the true position (delayed). */
    public static final GpsErrorModel NONE = new GpsErrorModel(0, 0, 0);

    /** Checks the deviations are finite and not negative. */
    public GpsErrorModel {
        if (!(biasStdDev >= 0) || !(noiseStdDev >= 0) || !(driftPerSqrtSecond >= 0)
                || Double.isInfinite(biasStdDev + noiseStdDev + driftPerSqrtSecond)) {
            throw new IllegalArgumentException("GPS error deviations must be finite and >= 0: "
                    + biasStdDev + ", " + noiseStdDev + ", " + driftPerSqrtSecond);
        }
    }

    /** Returns a constant bias plus white noise, with no drift. */
    public static GpsErrorModel of(double biasStdDev, double noiseStdDev) {
        return new GpsErrorModel(biasStdDev, noiseStdDev, 0);
    }

    /** Tells whether the model adds no error at all. */
    public boolean isNone() {
        return biasStdDev == 0 && noiseStdDev == 0 && driftPerSqrtSecond == 0;
    }
}
