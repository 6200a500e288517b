package org.mbcap.sim.radio;

/**
 * Answers how likely a frame is lost at a given distance on the reference's 802.11a link with
 * 5 dBi antennas: PER(d) = 5.335e−7·d² + 3.395e−5·d, fitted to real multicopter link
 * measurements (reference §7.4, "Range models", DISTANCE_5GHZ).
 */
public final class Wifi5GhzFit {

    /** Quadratic coefficient of the fit [1/m²]. */
    public static final double QUADRATIC = 5.335e-7;
    /** Linear coefficient of the fit [1/m]. */
    public static final double LINEAR = 3.395e-5;
    /**
     * The distance at which the fitted PER reaches 1, about 1337.6 m: the positive root of
     * QUADRATIC·d² + LINEAR·d = 1. No frame is decoded beyond it, but a frame from closer than
     * it is energy on the air: it blocks carrier sense and collides.
     */
    public static final double RANGE =
            (-LINEAR + Math.sqrt(LINEAR * LINEAR + 4 * QUADRATIC)) / (2 * QUADRATIC);

    private Wifi5GhzFit() {
    }

    /**
     * Returns the probability that a frame sent {@code distance} metres away is lost, clamped
     * to 1 beyond {@link #RANGE}.
     *
     * @throws IllegalArgumentException if the distance is negative or not finite
     */
    public static double packetErrorRate(double distance) {
        if (!(distance >= 0) || Double.isInfinite(distance)) {
            throw new IllegalArgumentException("distance must be finite and >= 0 m: " + distance);
        }
        return Math.min(1.0, (QUADRATIC * distance + LINEAR) * distance);
    }
}
