package org.mbcap.sim.copter;

/**
 * What the copter does when its mission ends at a waypoint, without a LAND or RTL item.
 */
public enum MissionEnd {
    /**
     * Stays in AUTO and holds at the last waypoint, as ArduCopter does ({@code
     * ModeAuto::exit_mission}; mavlink-notes §2.6).
     */
    HOLD,
    /**
     * Switches to LAND there and disarms on touch-down, as ArduSim forces at the end of an
     * MBCAP experiment ({@code forceExperimentEnd}; reference §7.2).
     */
    LAND
}
