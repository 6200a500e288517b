package org.mbcap.sim.export;

import java.util.Objects;
import org.mbcap.geo.UtmPoint;

/**
 * One telemetry sample of a flown path, as the simulation records it (4 Hz, like the
 * reference's GLOBAL_POSITION_INT log, §8).
 *
 * @param t time since the run start [s]
 * @param position UTM position, {@code z} above the run's reference altitude
 * @param heading heading [rad], clockwise from north
 * @param speed horizontal (ground) speed [m/s]
 * @param verticalSpeed vertical speed [m/s], positive up
 */
public record TrackPoint(double t, UtmPoint position, double heading, double speed,
        double verticalSpeed) {

    /** Checks that the sample is complete and finite. */
    public TrackPoint {
        Objects.requireNonNull(position, "position");
        if (!Double.isFinite(t) || !Double.isFinite(heading) || !Double.isFinite(speed)
                || !Double.isFinite(verticalSpeed)) {
            throw new IllegalArgumentException("sample values must be finite: t " + t
                    + ", heading " + heading + ", speed " + speed + ", vertical speed "
                    + verticalSpeed);
        }
    }
}
