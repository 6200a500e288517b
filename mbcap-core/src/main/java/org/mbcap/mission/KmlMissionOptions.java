package org.mbcap.mission;

import java.util.Objects;

/**
 * Holds how a KML path becomes a mission, as ArduSim's {@code KMLMINALTITUDE},
 * {@code KMLMISSIONEND} and {@code KMLWAYPOINTDELAY} settings do (reference §9.2, §11).
 *
 * @param minimumAltitude altitudes below this are raised to it [m]; Google Earth usually writes
 *     0, and the take-off must climb above 0 (reference §9.1); &gt; 0
 * @param missionEnd what the mission does after the last coordinate
 * @param waypointDelay how long the UAV hovers at each waypoint [s] (waypoint param1); &ge; 0
 */
public record KmlMissionOptions(double minimumAltitude, MissionEnd missionEnd,
        double waypointDelay) {

    /** Lists what may follow the last waypoint of a KML mission. */
    public enum MissionEnd {
        /** Nothing: the UAV hovers at the last waypoint. */
        UNMODIFIED,
        /** A NAV_LAND without position: land where the UAV is. */
        LAND,
        /** A NAV_RETURN_TO_LAUNCH: fly home and land. */
        RTL
    }

    /** The reference's defaults: 5 m minimum altitude, no added end, no hover at waypoints. */
    public static final KmlMissionOptions DEFAULTS =
            new KmlMissionOptions(5, MissionEnd.UNMODIFIED, 0);

    /** Checks that the minimum altitude is positive and the delay is not negative. */
    public KmlMissionOptions {
        Objects.requireNonNull(missionEnd, "missionEnd");
        if (!(minimumAltitude > 0 && Double.isFinite(minimumAltitude))) {
            throw new IllegalArgumentException("minimum altitude must be > 0 m, so the take-off"
                    + " climbs: " + minimumAltitude);
        }
        if (!(waypointDelay >= 0 && Double.isFinite(waypointDelay))) {
            throw new IllegalArgumentException("waypoint delay must be >= 0 s: " + waypointDelay);
        }
    }

    /** Returns these options with {@code altitude} as the minimum altitude. */
    public KmlMissionOptions withMinimumAltitude(double altitude) {
        return new KmlMissionOptions(altitude, missionEnd, waypointDelay);
    }

    /** Returns these options with {@code end} as the mission end. */
    public KmlMissionOptions withMissionEnd(MissionEnd end) {
        return new KmlMissionOptions(minimumAltitude, end, waypointDelay);
    }

    /** Returns these options with {@code delay} as the waypoint delay. */
    public KmlMissionOptions withWaypointDelay(double delay) {
        return new KmlMissionOptions(minimumAltitude, missionEnd, delay);
    }
}
