package org.mbcap.uav;

import java.util.Locale;
import java.util.Optional;

/**
 * What a UAV does when its mission ends in the air, without a LAND or RTL item of its own: the
 * {@code "end"} of the deployment's configuration and of a scenario's UAV.
 */
public enum FlightEnd {
    /** Lands where it is, as ArduSim ends an MBCAP experiment (reference §7.2); the default. */
    LAND,
    /** Returns home and lands (RTL). */
    RTL,
    /** Holds there in AUTO, as ArduCopter does at a mission's end (ModeAuto::exit_mission). */
    HOLD;

    /** Finds the end named {@code text} (land, rtl, hold), or empty. */
    public static Optional<FlightEnd> parse(String text) {
        for (FlightEnd end : values()) {
            if (end.name().toLowerCase(Locale.ROOT).equals(text)) {
                return Optional.of(end);
            }
        }
        return Optional.empty();
    }
}
