package org.mbcap.sim.world;

import java.util.List;
import java.util.Objects;
import java.util.OptionalDouble;
import org.mbcap.geo.UtmPoint;
import org.mbcap.mission.FlightPlan;
import org.mbcap.sim.copter.CopterMission;

/**
 * One UAV ready to fly: its mission as the virtual copter flies it, as the protocol predicts
 * along it, and as reports draw it, all in the run's UTM plane.
 *
 * @param id unique id; a higher id has right of way
 * @param speed planned speed [m/s]
 * @param startDelay take-off time after the run's start [s]
 * @param copterMission the mission the virtual copter flies
 * @param flightPlan the simplified mission of reference §9.3
 * @param plannedPath the mission's points, home first, for maps
 * @param guidedTakeoff the altitude above home [m] it climbs to in GUIDED before AUTO, if it
 *     does; else it starts the mission on the ground
 */
public record UavSetup(long id, double speed, double startDelay, CopterMission copterMission,
        FlightPlan flightPlan, List<UtmPoint> plannedPath, OptionalDouble guidedTakeoff) {

    /** Copies the path. */
    public UavSetup {
        plannedPath = List.copyOf(plannedPath);
        Objects.requireNonNull(guidedTakeoff, "guidedTakeoff");
    }

    /** A UAV that starts its mission on the ground. */
    public UavSetup(long id, double speed, double startDelay, CopterMission copterMission,
            FlightPlan flightPlan, List<UtmPoint> plannedPath) {
        this(id, speed, startDelay, copterMission, flightPlan, plannedPath,
                OptionalDouble.empty());
    }
}
