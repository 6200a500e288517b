package org.mbcap.uav.mavlink;

import io.dronefleet.mavlink.util.EnumValue;

/**
 * Reads MAVLink enum fields defensively: a message built or parsed without a field carries a
 * null {@link EnumValue}, which must read as "unknown", not crash the link's thread (found by
 * {@code MavlinkMessageFuzzTest}).
 */
final class Enums {

    /** The value of an absent enum field; no MAVLink enum uses it. */
    static final int ABSENT = -1;

    private Enums() {
    }

    /** Returns the wire value of {@code e}, or {@link #ABSENT} if there is none. */
    static int value(EnumValue<?> e) {
        return value(e, ABSENT);
    }

    /** Returns the wire value of {@code e}, or {@code absent} if there is none (flag sets: 0). */
    static int value(EnumValue<?> e, int absent) {
        return e == null ? absent : e.value();
    }
}
