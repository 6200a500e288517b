package org.mbcap.protocol;

import java.util.Optional;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.UtmPoint;

/**
 * What the CollisionDetector publishes for the Beaconing task and for observers: the fields
 * the beacon carries and what the prediction needs (paper §4.3).
 *
 * @param state the Fig. 2 state
 * @param event the 16-bit event counter sent on the wire
 * @param idAvoiding the UAV being dealt with, or {@link Beacon#NO_UAV}
 * @param riskPoint where the risk with {@code idAvoiding} was detected, sent in Go on please
 * @param safeSpot where the UAV moves aside to, in Moving aside
 * @param projectPath whether the prediction may project the position onto the mission (off
 *     after moving aside until the next waypoint is reached; reference §3.4 step 3.4)
 */
public record ProtocolStatus(ProtocolState state, int event, long idAvoiding,
        Optional<UtmPoint> riskPoint, Optional<UtmPoint> safeSpot, boolean projectPath) {

    /** The status of a UAV that has not met anyone. */
    public static final ProtocolStatus INITIAL = new ProtocolStatus(ProtocolState.NORMAL, 0,
            Beacon.NO_UAV, Optional.empty(), Optional.empty(), true);
}
