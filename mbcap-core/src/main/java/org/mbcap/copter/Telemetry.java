package org.mbcap.copter;

import java.util.OptionalDouble;
import org.mbcap.geo.UtmPoint;

/**
 * One snapshot of what the flight controller reports (reference §1.7: GLOBAL_POSITION_INT at
 * 4 Hz, plus mode, arming and mission progress).
 *
 * @param timeNanos when the sample was captured, on the node's clock [ns]
 * @param position position in the run's UTM plane; z above the run's reference altitude
 * @param groundSpeed horizontal speed [m/s]
 * @param verticalSpeed climb rate, positive up [m/s]
 * @param heading compass heading [rad], clockwise from north
 * @param mode flight mode
 * @param armed whether the motors are armed (the reference's "flying")
 * @param lastReachedSeq sequence number of the last MISSION_ITEM_REACHED (0 before any)
 * @param battery remaining battery fraction 0..1, if known
 */
public record Telemetry(long timeNanos, UtmPoint position, double groundSpeed,
        double verticalSpeed, double heading, FlightMode mode, boolean armed, int lastReachedSeq,
        OptionalDouble battery) {

    /** Checks the numbers are usable. */
    public Telemetry {
        if (position == null || mode == null || battery == null) {
            throw new IllegalArgumentException("position, mode and battery are required");
        }
        if (!(groundSpeed >= 0) || Double.isInfinite(groundSpeed)
                || !Double.isFinite(verticalSpeed) || !Double.isFinite(heading)) {
            throw new IllegalArgumentException("speeds and heading must be finite, ground "
                    + "speed >= 0: " + groundSpeed + ", " + verticalSpeed + ", " + heading);
        }
        if (lastReachedSeq < 0) {
            throw new IllegalArgumentException("mission sequence must be >= 0: "
                    + lastReachedSeq);
        }
    }
}
