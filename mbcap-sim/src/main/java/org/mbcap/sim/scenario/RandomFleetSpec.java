package org.mbcap.sim.scenario;

/**
 * The random fleet of paper §5.4.1 (Algorithms 1-2): {@code uavs} UAVs placed at random at
 * least {@code minDistance} apart in a square of side {@code areaSide} centred on the
 * scenario's origin, each flying a Gauss-Markov mission of {@code waypoints} waypoints with
 * segments of {@code segmentMin}..{@code segmentMax} metres and linearity {@code alpha},
 * bouncing inward at the area's edge.
 *
 * @param uavs number of UAVs (the paper: 25, 50, 75, 100)
 * @param areaSide side of the square area [m] (5000)
 * @param minDistance least distance between start points [m] (100)
 * @param segmentMin shortest mission segment [m] (250)
 * @param segmentMax longest mission segment [m] (500); below half the side
 * @param alpha linearity: 0 Brownian, 1 straight (0.75)
 * @param waypoints waypoints per mission, the start included (100)
 * @param altitude flight altitude above the reference [m]
 * @param speed planned speed of every UAV [m/s] (10)
 */
public record RandomFleetSpec(int uavs, double areaSide, double minDistance, double segmentMin,
        double segmentMax, double alpha, int waypoints, double altitude, double speed) {

    /** The paper's parameters for {@code uavs} UAVs at 10 m/s and 30 m. */
    public static RandomFleetSpec paper(int uavs) {
        return new RandomFleetSpec(uavs, 5000, 100, 250, 500, 0.75, 100, 30, 10);
    }

    /** Checks the ranges Algorithms 1-2 need to terminate. */
    public RandomFleetSpec {
        if (uavs < 1) {
            throw new IllegalArgumentException("uavs must be >= 1, was " + uavs);
        }
        if (!(areaSide > 0)) {
            throw new IllegalArgumentException("areaSide must be > 0 m, was " + areaSide);
        }
        if (!(minDistance >= 0) || minDistance >= areaSide / Math.sqrt(uavs)) {
            throw new IllegalArgumentException("minDistance must be >= 0 and below areaSide / "
                    + "sqrt(uavs) = " + areaSide / Math.sqrt(uavs) + " m (paper §5.4.1), was "
                    + minDistance);
        }
        if (!(segmentMin > 0) || segmentMax < segmentMin || segmentMax >= areaSide / 2) {
            throw new IllegalArgumentException("segments need 0 < segmentMin <= segmentMax < "
                    + "areaSide / 2, were " + segmentMin + ".." + segmentMax);
        }
        if (!(alpha >= 0 && alpha <= 1)) {
            throw new IllegalArgumentException("alpha must be within 0..1, was " + alpha);
        }
        if (waypoints < 2) {
            throw new IllegalArgumentException("waypoints must be >= 2, was " + waypoints);
        }
        if (!(altitude > 0)) {
            throw new IllegalArgumentException("altitude must be > 0 m, was " + altitude);
        }
        if (!(speed > 0 && speed <= 15)) {
            throw new IllegalArgumentException("speed must be within 0-15 m/s, was " + speed);
        }
    }
}
