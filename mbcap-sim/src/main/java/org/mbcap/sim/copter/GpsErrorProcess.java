package org.mbcap.sim.copter;

import java.util.random.RandomGenerator;

/**
 * Draws the {@link GpsErrorModel}'s error from the copter's own generator, so the same seed
 * gives the same errors (style.md §6.6). The bias (and its drift) is the error of the position
 * estimate the autopilot flies with; it is drawn when the copter is created and drifts from
 * sample to sample. The white noise is the reported position's own jitter, drawn per sample.
 */
final class GpsErrorProcess {

    private final GpsErrorModel model;
    private final RandomGenerator rng;
    private double biasX;
    private double biasY;
    private long lastNanos;
    private boolean sampled;
    private double noiseX;
    private double noiseY;

    GpsErrorProcess(GpsErrorModel model, RandomGenerator rng) {
        this.model = model;
        this.rng = rng;
        if (!model.isNone()) {
            biasX = model.biasStdDev() * rng.nextGaussian();
            biasY = model.biasStdDev() * rng.nextGaussian();
        }
    }

    /** Draws the drift since the last sample and the noise of the sample taken at {@code now}. */
    void draw(long now) {
        if (model.isNone()) {
            return;
        }
        if (sampled && model.driftPerSqrtSecond() > 0 && now > lastNanos) {
            double step = model.driftPerSqrtSecond() * Math.sqrt((now - lastNanos) * 1e-9);
            biasX += step * rng.nextGaussian();
            biasY += step * rng.nextGaussian();
        }
        sampled = true;
        lastNanos = now;
        noiseX = model.noiseStdDev() * rng.nextGaussian();
        noiseY = model.noiseStdDev() * rng.nextGaussian();
    }

    /** Returns the estimate's error east [m]: the bias (with its drift so far). */
    double biasX() {
        return biasX;
    }

    double biasY() {
        return biasY;
    }

    /** Returns the last sample's noise east [m]. */
    double noiseX() {
        return noiseX;
    }

    double noiseY() {
        return noiseY;
    }
}
