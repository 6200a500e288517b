package org.mbcap.mission;

import java.util.Objects;
import org.mbcap.geo.GeoPoint;

/**
 * Holds one mission item as MAVLink defines it: a command, the frame of its position, the
 * position itself (latitude, longitude and altitude as written in the file) and the four command
 * parameters.
 *
 * <p>For {@link MissionCommand#WAYPOINT} the parameters are the hold time [s], the acceptance
 * radius [m], the pass radius [m] and the yaw [deg]; other commands give them other meanings.
 * Items without a position (LAND here, RTL) carry latitude and longitude 0.
 *
 * @param command the MAVLink command
 * @param frame the frame {@code position}'s altitude refers to
 * @param position latitude, longitude and altitude (MAVLink param5..param7)
 * @param param1 MAVLink param1 (hold time [s] for a waypoint)
 * @param param2 MAVLink param2 (acceptance radius [m] for a waypoint)
 * @param param3 MAVLink param3 (pass radius [m] for a waypoint)
 * @param param4 MAVLink param4 (yaw [deg] for a waypoint)
 * @param autocontinue whether the autopilot goes on to the next item by itself
 */
public record MissionItem(MissionCommand command, MissionFrame frame, GeoPoint position,
        double param1, double param2, double param3, double param4, boolean autocontinue) {

    /** Checks that nothing is null and every parameter is finite. */
    public MissionItem {
        Objects.requireNonNull(command, "command");
        Objects.requireNonNull(frame, "frame");
        Objects.requireNonNull(position, "position");
        requireFinite(param1, "param1");
        requireFinite(param2, "param2");
        requireFinite(param3, "param3");
        requireFinite(param4, "param4");
    }

    /** Creates an item with all four parameters 0 that continues by itself. */
    public static MissionItem of(MissionCommand command, MissionFrame frame, GeoPoint position) {
        return new MissionItem(command, frame, position, 0, 0, 0, 0, true);
    }

    /**
     * Tests whether the item has a position, that is latitude and longitude are not both 0
     * (MAVLink's convention for "no position", reference §9.3).
     */
    public boolean hasCoordinates() {
        return position.latitudeDeg() != 0 || position.longitudeDeg() != 0;
    }

    private static void requireFinite(double value, String name) {
        if (!Double.isFinite(value)) {
            throw new IllegalArgumentException(name + " must be finite: " + value);
        }
    }
}
