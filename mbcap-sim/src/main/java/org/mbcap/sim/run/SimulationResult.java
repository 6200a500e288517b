package org.mbcap.sim.run;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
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
 * @param pace what the autopilots' clocks ran at, in a run over MAVLink; else empty
 */
public record SimulationResult(Scenario scenario, List<SimUav> uavs,
        List<CollisionMonitor.Event> collisions, double minSeparation,
        double[] uavMinSeparations, ChannelStats channel,
        List<Marker> markers, double simulatedSeconds, double wallSeconds, boolean interrupted,
        long schedulerEvents, Optional<Pace> pace) {

    /** Beyond this, autopilots that lag the speed-up asked for are said to (issue 17 §3). */
    public static final double LAG_WARNING = 0.10;

    /**
     * The speed-up of a run over MAVLink: asked for, and what the autopilots' own clocks
     * (SYSTEM_TIME time_boot_ms against the wall) really ran at.
     *
     * @param asked the {@code --speedup} asked for
     * @param achieved the mean of the autopilots' rates; NaN if none was measured
     * @param perUav each UAV's autopilot's rate, by id
     * @param followed whether the run's clock followed them (real SITL processes) rather than
     *     being the in-process copters' exact clock
     */
    public record Pace(double asked, double achieved, Map<Long, Double> perUav,
            boolean followed) {
        /** Copies the rates. */
        public Pace {
            perUav = java.util.Collections.unmodifiableMap(new java.util.TreeMap<>(perUav));
        }

        /** Tells whether the autopilots ran more than 10 % behind what was asked. */
        public boolean lagging() {
            return !Double.isNaN(achieved) && achieved < asked * (1 - LAG_WARNING);
        }
    }

    /** Returns this result with {@code p} as its pace. */
    public SimulationResult withPace(Pace p) {
        return new SimulationResult(scenario, uavs, collisions, minSeparation,
                uavMinSeparations, channel, markers, simulatedSeconds, wallSeconds,
                interrupted, schedulerEvents, Optional.of(p));
    }

    /** Returns the UAVs that could not fly, by id, with their reasons. */
    public Map<Long, String> failures() {
        Map<Long, String> out = new LinkedHashMap<>();
        for (SimUav u : uavs) {
            u.failure().ifPresent(f -> out.put(u.id(), f));
        }
        return out;
    }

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
                schedulerEvents, Optional.empty());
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

    /** Counts every collision event of {@code severity}, landing UAVs included. */
    public long allCollisions(CollisionMonitor.Severity severity) {
        return collisions.stream().filter(e -> e.severity() == severity).count();
    }

    /**
     * Counts the collision events of {@code severity}, leaving out those with a landing UAV:
     * the paper's way (Table 4, reference §7.5), which the paper reproduction keeps.
     */
    public long collisionsWithoutLanding(CollisionMonitor.Severity severity) {
        return collisions.stream().filter(e -> e.severity() == severity
                && !e.involvesLanding()).count();
    }
}
