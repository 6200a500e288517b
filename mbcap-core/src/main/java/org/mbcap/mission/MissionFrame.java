package org.mbcap.mission;

import java.util.Optional;

/**
 * Lists the MAVLink coordinate frames ({@code MAV_FRAME}) a mission item may use: the global
 * ones that a {@link org.mbcap.geo.GeoPoint} can express, plus {@link #MISSION} for items
 * without a position.
 *
 * <p>The frame says what the item's altitude is measured from. Local frames (LOCAL_NED 1, body
 * frames) are not accepted: their x and y are metres, not degrees.
 */
public enum MissionFrame {
    /** MAV_FRAME_GLOBAL: altitude above mean sea level. */
    GLOBAL(0),
    /** MAV_FRAME_MISSION: a command without a position (QGC writes it for some NAV items). */
    MISSION(2),
    /** MAV_FRAME_GLOBAL_RELATIVE_ALT: altitude relative to home; the take-off must use it. */
    GLOBAL_RELATIVE_ALT(3),
    /** MAV_FRAME_GLOBAL_INT: as {@link #GLOBAL}, sent with integer degE7 coordinates. */
    GLOBAL_INT(5),
    /** MAV_FRAME_GLOBAL_RELATIVE_ALT_INT: as {@link #GLOBAL_RELATIVE_ALT}, integer degE7. */
    GLOBAL_RELATIVE_ALT_INT(6),
    /** MAV_FRAME_GLOBAL_TERRAIN_ALT: altitude above the terrain under the item. */
    GLOBAL_TERRAIN_ALT(10),
    /** MAV_FRAME_GLOBAL_TERRAIN_ALT_INT: as {@link #GLOBAL_TERRAIN_ALT}, integer degE7. */
    GLOBAL_TERRAIN_ALT_INT(11);

    private final int id;

    MissionFrame(int id) {
        this.id = id;
    }

    /** Returns the MAVLink frame id. */
    public int id() {
        return id;
    }

    /** Finds the frame with MAVLink id {@code id}, or empty if mbcap does not accept it. */
    public static Optional<MissionFrame> fromId(int id) {
        for (MissionFrame frame : values()) {
            if (frame.id == id) {
                return Optional.of(frame);
            }
        }
        return Optional.empty();
    }
}
