package org.mbcap.sim.run;

import java.util.Arrays;
import java.util.List;
import java.util.Optional;
import org.mbcap.beacon.BeaconSecurity;
import org.mbcap.copter.Copter;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.UtmPoint;
import org.mbcap.net.Radio;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.protocol.ProtocolListener;
import org.mbcap.runtime.UavNode;
import org.mbcap.sim.copter.MissionEnd;
import org.mbcap.sim.copter.VirtualCopter;
import org.mbcap.sim.engine.RandomStreams;
import org.mbcap.sim.fleet.FleetBuilder;
import org.mbcap.sim.fleet.RunRecorder;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.radio.ChannelStats;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.world.CollisionMonitor;
import org.mbcap.sim.world.LandingRule;
import org.mbcap.sim.world.UavSetup;

/**
 * Wires one run's fleet the same way for every engine: the UAVs' setups and the run's random
 * streams, each UAV's protocol node with its events recorded, the collision monitor and the
 * result at the close. The engines differ only in their clock and driver: {@link Simulation}
 * steps virtual copters from an event scheduler on virtual time, {@link RealTimeSimulation}
 * from a physics thread on the system clock, {@link ViaMavlinkSimulation} flies SITL copters
 * over MAVLink on the vehicles' clock.
 *
 * <p>{@link #check(long)} is the one place every engine hands the fleet's ground truth over,
 * every {@link #MONITOR_PERIOD}: where a fleet-wide observer would be attached.
 *
 * <p>Not thread-safe on its own: each engine places and checks from one thread; the recorder
 * is thread-safe, so protocol events may arrive from the nodes' threads.
 */
final class FleetWiring {

    /** Ground truth is checked for collisions this often [ns]. */
    static final long MONITOR_PERIOD = 100_000_000L;

    private final Scenario scenario;
    private final RunOptions options;
    private final Optional<MbcapParams> params;
    private final RandomStreams streams;
    private final List<UavSetup> setups;
    private final long[] ids;
    private final List<SimUav> uavs;
    private final RunRecorder recorder;
    private final CollisionMonitor monitor;
    /** Per UAV: 0 not known yet, 1 it lands after its last waypoint, 2 it holds there. */
    private final byte[] landsAtEnd;

    /**
     * Wires the fleet of {@code scenario}, its times (and the event log's) counted from {@code
     * t0} on the engine's clock, the UAVs' true positions read by {@code truth} (under whatever
     * lock the engine needs).
     */
    FleetWiring(Scenario scenario, RunOptions options, long t0, RunRecorder.Positions truth) {
        this.scenario = scenario;
        this.options = options;
        this.params = scenario.params();
        this.streams = new RandomStreams(scenario.seed());
        this.setups = FleetBuilder.build(scenario);
        this.ids = setups.stream().mapToLong(UavSetup::id).toArray();
        this.uavs = Arrays.asList(new SimUav[setups.size()]);
        this.landsAtEnd = new byte[setups.size()];
        options.eventLog().ifPresent(l -> l.rebase(t0));
        this.recorder = new RunRecorder(options.eventLog(), t0, truth);
        this.monitor = CollisionMonitor.paper(ids);
        monitor.onClose(recorder::onCollision);
    }

    Scenario scenario() {
        return scenario;
    }

    RunOptions options() {
        return options;
    }

    /** Returns the protocol the UAVs fly, if any: none flies a baseline run. */
    Optional<MbcapParams> params() {
        return params;
    }

    RandomStreams streams() {
        return streams;
    }

    /** Returns the UAVs' setups, in the order of their indices. */
    List<UavSetup> setups() {
        return setups;
    }

    /** Returns the UAVs' ids, in the order of their indices. */
    long[] ids() {
        return ids;
    }

    RunRecorder recorder() {
        return recorder;
    }

    /**
     * Creates the protocol node of UAV {@code index}, flying {@code copter} and beaconing
     * through {@code radio} with {@code keys}; its events are recorded, then told to {@code
     * also}. The run must fly a protocol.
     */
    UavNode node(int index, Copter copter, Radio radio, BeaconSecurity keys,
            ProtocolListener also) {
        UavSetup s = setups.get(index);
        return new UavNode(s.id(), params.orElseThrow(), copter, radio, s.flightPlan(),
                s.speed(), e -> {
                    recorder.onProtocolEvent(uavs.get(index), e);
                    also.onEvent(e);
                }, keys);
    }

    /** As {@link #node(int, Copter, Radio, BeaconSecurity, ProtocolListener)}, told no one. */
    UavNode node(int index, Copter copter, Radio radio, BeaconSecurity keys) {
        return node(index, copter, radio, keys, ProtocolListener.IGNORE);
    }

    /**
     * Adds UAV {@code index} to the fleet: {@code model} its copter as tracks and metrics read
     * it, {@code node} its protocol node or null when it flies none. Returns the UAV.
     */
    SimUav add(int index, VirtualCopter model, UavNode node) {
        SimUav u = new SimUav(setups.get(index), model, node);
        uavs.set(index, u);
        return u;
    }

    /** Returns the fleet, every UAV {@link #add added}, in the order of their indices. */
    List<SimUav> uavs() {
        return uavs;
    }

    /**
     * Places UAV {@code index} for the next {@link #check}: at true position {@code p},
     * counting if {@code airborne}, and landing as the reference's detector counts it (§7.5):
     * in LAND ({@code mode}), or past the last waypoint ({@code lastReachedSeq}) on the way
     * down, {@code end} what its copter does when a mission ends at a waypoint.
     */
    void place(int index, UtmPoint p, boolean airborne, FlightMode mode, int lastReachedSeq,
            MissionEnd end) {
        // Landing as the reference's detector counts it (§7.5): in LAND, or past the last
        // waypoint on the way down; the protocol is off then (paper §4.4). A UAV holding at
        // its last waypoint is not landing (LandingRule, issue 20).
        monitor.place(index, p, airborne, LandingRule.landing(mode == FlightMode.LAND,
                setups.get(index).flightPlan().isFinished(lastReachedSeq),
                landsAtEnd(index, end)));
    }

    /** Whether UAV {@code index} goes down after its last waypoint ({@code end}: its copter). */
    private boolean landsAtEnd(int index, MissionEnd end) {
        if (landsAtEnd[index] == 0) {
            landsAtEnd[index] = LandingRule.landsAtEnd(setups.get(index).copterMission(), end)
                    ? (byte) 1 : (byte) 2;
        }
        return landsAtEnd[index] == 1;
    }

    /** Checks the fleet for collisions at {@code now}, where {@link #place} put each UAV. */
    void check(long now) {
        monitor.check(recorder.seconds(now));
    }

    /**
     * Reports progress, if the run was asked to: {@code seconds} flown, at {@code pace}
     * simulated seconds per wall second, {@code flying} UAVs in the air.
     */
    void progress(double seconds, double pace, int flying) {
        options.progress().ifPresent(p -> p.report(seconds, scenario.timeLimit(), pace,
                monitor.count(CollisionMonitor.Severity.SOFT, false)
                        + monitor.count(CollisionMonitor.Severity.SOFT, true),
                monitor.count(CollisionMonitor.Severity.HARD, false)
                        + monitor.count(CollisionMonitor.Severity.HARD, true), flying));
    }

    /**
     * Closes the run at {@code t} seconds: ends the UAVs' state spans and the monitor's open
     * collisions, and gathers the result, {@code channel} the radios' counters.
     */
    SimulationResult close(ChannelStats channel, double t, long wallStart, boolean interrupted,
            long schedulerEvents) {
        return SimulationResult.close(scenario, uavs, monitor, channel, recorder.markers(), t,
                wallStart, interrupted, schedulerEvents);
    }
}
