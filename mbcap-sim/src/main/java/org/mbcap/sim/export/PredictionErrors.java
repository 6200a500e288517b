package org.mbcap.sim.export;

import java.util.List;

/**
 * How far one UAV's beacons' predicted points were from where it really flew (reference §8),
 * summarised per beacon and per prediction horizon.
 *
 * @param uavId the UAV
 * @param hop the time between consecutive predicted points [s]
 * @param perBeacon one entry per beacon with at least one point inside the real path's span
 * @param perHorizon one entry per point index k that has at least one sample, k ascending
 */
public record PredictionErrors(long uavId, double hop, List<PerBeacon> perBeacon,
        List<PerHorizon> perHorizon) {

    /** Copies the lists. */
    public PredictionErrors {
        perBeacon = List.copyOf(perBeacon);
        perHorizon = List.copyOf(perHorizon);
    }

    /**
     * The error of one beacon's points.
     *
     * @param t the beacon's capture time [s]
     * @param max the largest horizontal error among its points [m]
     * @param mean the mean horizontal error of its points [m]
     * @param samples how many of its points fell inside the real path's span
     */
    public record PerBeacon(double t, double max, double mean, int samples) {
    }

    /**
     * The error of point index k over all beacons.
     *
     * @param k the point index, 0 being the position at capture time
     * @param horizon how far ahead point k predicts, k * hop [s]
     * @param max the largest horizontal error [m]
     * @param mean the mean horizontal error [m]
     * @param samples how many beacons had a point k inside the real path's span
     */
    public record PerHorizon(int k, double horizon, double max, double mean, int samples) {
    }
}
