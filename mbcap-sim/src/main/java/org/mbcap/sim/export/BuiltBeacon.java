package org.mbcap.sim.export;

import java.util.List;
import org.mbcap.geo.UtmPoint;

/**
 * A beacon as its sender built it (not the resends of the same content, reference §8), with
 * the time its data was captured.
 *
 * @param uavId the sender
 * @param t the data capture time [s since the run start]
 * @param points the current position (k = 0) then the predicted ones; point k is predicted
 *     for {@code t + k * hop} (paper §4.3)
 */
public record BuiltBeacon(long uavId, double t, List<UtmPoint> points) {

    /** Copies the points and checks the time. */
    public BuiltBeacon {
        if (!Double.isFinite(t)) {
            throw new IllegalArgumentException("beacon time must be finite: " + t);
        }
        points = List.copyOf(points);
    }
}
