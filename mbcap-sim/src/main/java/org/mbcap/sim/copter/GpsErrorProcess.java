package org.mbcap.sim.copter;

import java.util.random.RandomGenerator;

/**
 * Draws the {@link GpsErrorModel}'s error sample by sample from the copter's own generator, so
 * the same seed gives the same errors (style.md §6.6).
 */
final class GpsErrorProcess {

    private final GpsErrorModel model;
    private final RandomGenerator rng;
    private double biasX;
    private double biasY;
    private long lastNanos;
    private boolean started;
    private double errorX;
    private double errorY;

    GpsErrorProcess(GpsErrorModel model, RandomGenerator rng) {
        this.model = model;
        this.rng = rng;
    }

    /** Draws the error of the sample taken at {@code now}; read it with errorX/errorY. */
    void draw(long now) {
        if (model.isNone()) {
            return;
        }
        if (!started) {
            started = true;
            biasX = model.biasStdDev() * rng.nextGaussian();
            biasY = model.biasStdDev() * rng.nextGaussian();
        } else if (model.driftPerSqrtSecond() > 0 && now > lastNanos) {
            double step = model.driftPerSqrtSecond() * Math.sqrt((now - lastNanos) * 1e-9);
            biasX += step * rng.nextGaussian();
            biasY += step * rng.nextGaussian();
        }
        lastNanos = now;
        errorX = biasX + model.noiseStdDev() * rng.nextGaussian();
        errorY = biasY + model.noiseStdDev() * rng.nextGaussian();
    }

    double errorX() {
        return errorX;
    }

    double errorY() {
        return errorY;
    }
}
