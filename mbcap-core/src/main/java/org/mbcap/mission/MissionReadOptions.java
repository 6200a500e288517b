package org.mbcap.mission;

import java.util.Objects;

/**
 * Holds how a mission file is read: how a KML path becomes a mission, and whether a mission
 * without a take-off item is accepted because the copter is flown up in GUIDED before AUTO (as
 * many operators fly, and as the deployment jar always does).
 *
 * @param kml how a KML path becomes a mission
 * @param guidedTakeoff whether a mission that does not start with a take-off is accepted
 */
public record MissionReadOptions(KmlMissionOptions kml, boolean guidedTakeoff) {

    /** The reference's KML options; a take-off item is required (ArduCopter AUTO on the ground). */
    public static final MissionReadOptions DEFAULTS =
            new MissionReadOptions(KmlMissionOptions.DEFAULTS, false);

    /** Checks the KML options are given. */
    public MissionReadOptions {
        Objects.requireNonNull(kml, "kml");
    }

    /** Returns these options with {@code guided} for the GUIDED take-off. */
    public MissionReadOptions withGuidedTakeoff(boolean guided) {
        return new MissionReadOptions(kml, guided);
    }

    /** Returns these options with {@code options} for KML. */
    public MissionReadOptions withKml(KmlMissionOptions options) {
        return new MissionReadOptions(options, guidedTakeoff);
    }
}
