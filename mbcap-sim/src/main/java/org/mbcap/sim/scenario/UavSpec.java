package org.mbcap.sim.scenario;

import org.mbcap.mission.Mission;

/**
 * One UAV of a scenario.
 *
 * @param id unique id; a higher id has right of way (paper §4.1)
 * @param speed planned horizontal speed [m/s], 0 < speed <= 15
 * @param mission the mission it flies, take-off first
 * @param missionSource where the mission came from (a file, or "inline")
 * @param startDelay seconds after the run's start at which it takes off
 */
public record UavSpec(long id, double speed, Mission mission, String missionSource,
        double startDelay) {

    /** Checks the ranges. */
    public UavSpec {
        if (!(speed > 0 && speed <= 15)) {
            throw new IllegalArgumentException("speed must be within 0-15 m/s, was " + speed);
        }
        if (!(startDelay >= 0)) {
            throw new IllegalArgumentException("startDelay must be >= 0 s, was " + startDelay);
        }
    }
}
