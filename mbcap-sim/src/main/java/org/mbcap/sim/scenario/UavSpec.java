package org.mbcap.sim.scenario;

import java.util.List;
import java.util.Objects;
import java.util.OptionalDouble;
import org.mbcap.mission.Mission;

/**
 * One UAV of a scenario.
 *
 * @param id unique id; a higher id has right of way (paper §4.1)
 * @param speed planned horizontal speed [m/s], 0 < speed <= 15
 * @param mission the mission it flies, with the scenario's "end" applied
 * @param missionSource where the mission came from (a file, or "inline")
 * @param startDelay seconds after the run's start at which it takes off
 * @param guidedTakeoff the altitude above home [m] it climbs to in GUIDED before AUTO, if
 *     the scenario asks for that ("guidedTakeoff"); else it starts the mission on the ground
 * @param notes what the loader warned about or decided for this UAV, one line each, for the
 *     user (the mission's warnings first)
 */
public record UavSpec(long id, double speed, Mission mission, String missionSource,
        double startDelay, OptionalDouble guidedTakeoff, List<String> notes) {

    /** Checks the ranges. */
    public UavSpec {
        if (!(speed > 0 && speed <= 15)) {
            throw new IllegalArgumentException("speed must be within 0-15 m/s, was " + speed);
        }
        if (!(startDelay >= 0)) {
            throw new IllegalArgumentException("startDelay must be >= 0 s, was " + startDelay);
        }
        Objects.requireNonNull(guidedTakeoff, "guidedTakeoff");
        notes = List.copyOf(notes);
        if (guidedTakeoff.isEmpty() && !mission.startsWithTakeoff()) {
            throw new IllegalArgumentException("a mission without a take-off item needs a"
                    + " GUIDED take-off first");
        }
    }

    /** A UAV that starts its mission on the ground, without notes. */
    public UavSpec(long id, double speed, Mission mission, String missionSource,
            double startDelay) {
        this(id, speed, mission, missionSource, startDelay, OptionalDouble.empty(), List.of());
    }
}
