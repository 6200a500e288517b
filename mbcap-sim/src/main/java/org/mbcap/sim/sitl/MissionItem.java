package org.mbcap.sim.sitl;

/**
 * One mission item as the vehicle stores it and downloads it again: MISSION_ITEM_INT's fields
 * after {@link MissionItemCodec} has kept what AP_Mission keeps of them (so the upload
 * {@code frame 6} comes back as {@code frame 3}, altitudes to the centimetre).
 *
 * @param command the MAV_CMD number
 * @param frame MAV_FRAME: 0 (absolute), 3 (relative to home) or 10 (above terrain) for items
 *     with a location, 0 for the others
 * @param param1 param1
 * @param param2 param2
 * @param param3 param3
 * @param param4 param4
 * @param x latitude [degE7] for items with a location
 * @param y longitude [degE7] for items with a location
 * @param z altitude [m] for items with a location
 * @param hasLocation whether x, y, z are a position (AP_Mission's {@code stored_in_location})
 */
public record MissionItem(int command, int frame, float param1, float param2, float param3,
        float param4, int x, int y, float z, boolean hasLocation) {

    /** MAV_FRAME_GLOBAL: altitude above mean sea level. */
    public static final int FRAME_GLOBAL = 0;
    /** MAV_FRAME_GLOBAL_RELATIVE_ALT: altitude above home. */
    public static final int FRAME_RELATIVE = 3;
    /** MAV_FRAME_GLOBAL_TERRAIN_ALT: altitude above the terrain. */
    public static final int FRAME_TERRAIN = 10;

    /** Tells whether the item's altitude is above mean sea level. */
    public boolean absoluteAltitude() {
        return frame == FRAME_GLOBAL;
    }

    /** Tells whether the item names a latitude and longitude (0, 0 means "where it is"). */
    public boolean hasHorizontalPosition() {
        return hasLocation && (x != 0 || y != 0);
    }
}
