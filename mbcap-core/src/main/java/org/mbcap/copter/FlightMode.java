package org.mbcap.copter;

/**
 * ArduCopter flight modes, with the {@code custom_mode} numbers its HEARTBEAT carries
 * (reference §7.2; mavlink-notes §1.4).
 */
public enum FlightMode {
    STABILIZE(0),
    ALT_HOLD(2),
    /** Flies the mission. */
    AUTO(3),
    /** Flies to a position target; MBCAP moves aside in it. */
    GUIDED(4),
    /** Holds position under pilot control; the companion's "recover" ends here. */
    LOITER(5),
    RTL(6),
    CIRCLE(7),
    LAND(9),
    POSHOLD(16),
    /** Stops as fast as it can and holds; MBCAP's Stand still uses it (reference §3.1). */
    BRAKE(17),
    SMART_RTL(21),
    /** A mode this enum does not know. */
    UNKNOWN(-1);

    private final int customMode;

    FlightMode(int customMode) {
        this.customMode = customMode;
    }

    /** Returns ArduCopter's custom mode number, or -1 for {@link #UNKNOWN}. */
    public int customMode() {
        return customMode;
    }

    /** Returns the mode with custom mode number {@code customMode}, or {@link #UNKNOWN}. */
    public static FlightMode fromCustomMode(long customMode) {
        for (FlightMode m : values()) {
            if (m.customMode == customMode && m != UNKNOWN) {
                return m;
            }
        }
        return UNKNOWN;
    }
}
