package org.mbcap.protocol;

import java.util.List;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.UtmPoint;

/**
 * The prediction a UAV last built for its own beacon, as its CollisionDetector compares it
 * with the others' (paper §4.4).
 *
 * @param captureNanos when the data it is built from was captured; point k is predicted for
 *     {@code captureNanos + k * hop}
 * @param builtIn the protocol state it was built in
 * @param speed ground speed at capture [m/s]
 * @param points current position first, then the predicted ones
 */
public record OwnPrediction(long captureNanos, ProtocolState builtIn, double speed,
        List<UtmPoint> points) {

    /** Copies the points. */
    public OwnPrediction {
        points = List.copyOf(points);
    }
}
