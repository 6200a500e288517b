package org.mbcap.sim.run;

import java.util.List;
import org.mbcap.sim.export.Marker;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.radio.ChannelStats;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.world.CollisionMonitor;

/**
 * What a run produced: the UAVs with their recordings, the collision events, the channel's
 * counters and the run's times.
 *
 * @param scenario the scenario flown
 * @param uavs every UAV, in order of id
 * @param collisions every collision event (soft and hard)
 * @param minSeparation smallest horizontal distance between two airborne UAVs [m]
 * @param uavMinSeparations the smallest distance of each UAV (same order) to another [m]
 * @param channel the channel's counters over the run
 * @param markers risks, stops, emergency landings and collisions, for maps
 * @param simulatedSeconds simulated time at the end [s]
 * @param wallSeconds wall time the run took [s]
 * @param interrupted whether the run ended early (Ctrl-C) rather than complete or timed out
 * @param schedulerEvents events the scheduler ran
 */
public record SimulationResult(Scenario scenario, List<SimUav> uavs,
        List<CollisionMonitor.Event> collisions, double minSeparation,
        double[] uavMinSeparations, ChannelStats channel,
        List<Marker> markers, double simulatedSeconds, double wallSeconds, boolean interrupted,
        long schedulerEvents) {

    /**
     * Ends a run at simulated second {@code t}: closes every UAV's state timeline and the
     * monitor's open collisions, and gathers the result (the same close for the fast-time and
     * both real-time engines).
     */
    static SimulationResult close(Scenario scenario, List<SimUav> uavs, CollisionMonitor monitor,
            ChannelStats channel, List<Marker> markers, double t, long wallStart,
            boolean interrupted, long schedulerEvents) {
        for (SimUav u : uavs) {
            u.closeStates(t);
        }
        monitor.finish(t);
        double[] perUav = new double[uavs.size()];
        for (int i = 0; i < perUav.length; i++) {
            perUav[i] = monitor.minSeparationOf(i);
        }
        double wall = (System.nanoTime() - wallStart) / 1e9;
        return new SimulationResult(scenario, List.copyOf(uavs), monitor.events(),
                monitor.minSeparation(), perUav, channel, markers, t, wall, interrupted,
                schedulerEvents);
    }

    /** Returns the smallest distance UAV {@code index} came to another airborne UAV [m]. */
    public double uavMinSeparation(int index) {
        return uavMinSeparations[index];
    }

    /** Returns the real-time factor: simulated seconds per wall second. */
    public double realTimeFactor() {
        return simulatedSeconds / Math.max(wallSeconds, 1e-9);
    }

    /** Tells whether every UAV finished its mission (landed and disarmed). */
    public boolean allFinished() {
        return uavs.stream().allMatch(u -> !Double.isNaN(u.finishedAt()));
    }

    /** Counts the collision events of {@code severity}, leaving out those with a landing UAV. */
    public long collisions(CollisionMonitor.Severity severity) {
        return collisions.stream().filter(e -> e.severity() == severity
                && !e.involvesLanding()).count();
    }
}
