package org.mbcap.sim.world;

import org.mbcap.sim.copter.CopterMission;
import org.mbcap.sim.copter.Leg;
import org.mbcap.sim.copter.LegKind;
import org.mbcap.sim.copter.MissionEnd;

/**
 * When the collision monitor counts a UAV as landing (reference §7.5, the paper's way of
 * leaving landing UAVs out of Table 4): in LAND, or past its last waypoint on a mission that
 * ends on the ground (a LAND or RTL item, or a copter that lands when its mission ends). A UAV
 * that holds at its last waypoint ({@code "end": "hold"}) hovers there for ever: it is not
 * landing, and its collisions count with the others' (issue 20, item 3).
 */
public final class LandingRule {

    private LandingRule() {
    }

    /**
     * Tells whether a UAV flying {@code mission} goes down once its last waypoint is reached;
     * {@code end} is what its copter does when a mission ends at a waypoint.
     */
    public static boolean landsAtEnd(CopterMission mission, MissionEnd end) {
        if (end == MissionEnd.LAND) {
            return true;
        }
        for (Leg leg : mission.legs()) {
            if (leg.kind() == LegKind.LAND || leg.kind() == LegKind.RETURN_TO_LAUNCH) {
                return true;
            }
        }
        return false;
    }

    /**
     * Tells whether a UAV counts as landing: in LAND mode, or past its last waypoint
     * ({@code finished}) on a mission that {@link #landsAtEnd lands at its end}.
     */
    public static boolean landing(boolean inLandMode, boolean finished, boolean landsAtEnd) {
        return inLandMode || finished && landsAtEnd;
    }
}
