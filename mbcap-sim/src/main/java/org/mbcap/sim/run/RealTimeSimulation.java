package org.mbcap.sim.run;

import java.io.IOException;
import java.time.InstantSource;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import org.mbcap.control.AgentSetup;
import org.mbcap.control.ControlAgent;
import org.mbcap.control.ControlEndpoint;
import org.mbcap.runtime.Clock;
import org.mbcap.runtime.ThreadedRunner;
import org.mbcap.protocol.ProtocolListener;
import org.mbcap.runtime.UavNode;
import org.mbcap.sim.copter.CopterConfig;
import org.mbcap.sim.copter.SynchronizedCopter;
import org.mbcap.sim.copter.VehicleProfile;
import org.mbcap.sim.copter.VirtualCopter;
import org.mbcap.sim.engine.RandomStreams;
import org.mbcap.sim.fleet.BeaconKeys;
import org.mbcap.sim.fleet.FleetBuilder;
import org.mbcap.sim.fleet.RunRecorder;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.scenario.ControlSettings;
import org.mbcap.sim.scenario.CopterParams;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.world.UavSetup;
import org.mbcap.uav.mavlink.gcs.Geo;
import org.mbcap.uav.mavlink.gcs.LiveFleet;

/**
 * A real-time run of one scenario: the same protocol nodes as on a UAV, each on its three
 * {@link ThreadedRunner} threads and the system clock, over virtual copters stepped by a
 * physics thread. Beacons travel over the simulated channel (driven by its own thread in step
 * with the wall clock) or, with {@code udp}, over real UDP broadcast on the loopback network.
 * With {@link ControlSettings}, every UAV also answers the fleet companion's control protocol
 * over real UDP (status, commands, acks; docs/protocol.md), as on a real UAV. Not
 * reproducible to the bit (threads and the wall clock decide the order), but the outcome
 * should match the fast-time run's.
 */
public final class RealTimeSimulation {

    private static final long PHYSICS_PERIOD = 20_000_000L;
    private static final long MONITOR_PERIOD = FleetWiring.MONITOR_PERIOD;

    private final Scenario scenario;
    private final RunOptions options;
    private final boolean udp;
    private final int udpPort;
    private final Optional<ControlSettings> control;
    private final Clock clock = Clock.system();
    private LiveFleet live = LiveFleet.NONE;

    /** Prepares a real-time run; with {@code udp}, beacons go over real loopback UDP. */
    public RealTimeSimulation(Scenario scenario, RunOptions options, boolean udp) {
        this(scenario, options, udp, Optional.empty());
    }

    /**
     * Prepares a real-time run whose UAVs also answer the fleet companion's control protocol
     * as {@code control} says (docs/protocol.md). With control, a UAV that has flown and is
     * back on the ground, disarmed, counts as done (a companion may land it short of its
     * mission), and with {@code waitStart} the time limit counts from the first start.
     */
    public RealTimeSimulation(Scenario scenario, RunOptions options, boolean udp,
            Optional<ControlSettings> control) {
        this(scenario, options, udp, 0, control);
    }

    /**
     * Prepares a real-time run as above whose UDP beacons (with {@code udp}) go to port {@code
     * udpPort} of 127.255.255.255, where a tool such as {@code mbcap-companion beacons} can
     * listen; 0 takes a free port.
     */
    public RealTimeSimulation(Scenario scenario, RunOptions options, boolean udp, int udpPort,
            Optional<ControlSettings> control) {
        this.scenario = scenario;
        this.options = options;
        this.udp = udp;
        this.udpPort = udpPort;
        this.control = control;
    }

    /** Shows the fleet to ground stations, as {@code fleet} says. */
    public RealTimeSimulation showTo(LiveFleet fleet) {
        this.live = fleet;
        return this;
    }

    /** Returns a UDP port free on this host now, for {@code udpPort}. */
    public static int freeUdpPort() {
        return RealTimeRadios.freePort();
    }

    /** Flies the scenario in real time and returns the result. */
    public SimulationResult run() throws IOException {
        long t0 = clock.nanoTime();
        Map<Long, SynchronizedCopter> byId = new ConcurrentHashMap<>();
        FleetWiring fleet = new FleetWiring(scenario, options, t0,
                u -> byId.get(u.id()).truePosition());
        List<SynchronizedCopter> copters = new ArrayList<>();
        List<UavSetup> setups = fleet.setups();
        RandomStreams streams = fleet.streams();
        List<ThreadedRunner> runners = new ArrayList<>();
        RealTimeRadios radios = new RealTimeRadios(udp, udpPort, scenario.channel(), streams);
        StartGate gate = new StartGate(setups.size(), clock, t0,
                control.map(ControlSettings::waitStart).orElse(false));
        List<ControlAgent> agents = new ArrayList<>();
        for (int i = 0; i < setups.size(); i++) {
            UavSetup s = setups.get(i);
            VehicleProfile vehicle = scenario.vehicle();
            CopterConfig config = vehicle.defaults().withWpSpeed(s.speed());
            VirtualCopter vc = new VirtualCopter(s.id(), vehicle, config, s.copterMission(),
                    scenario.wind(), scenario.gpsError(), streams.stream("gps", s.id()), t0);
            CopterParams.apply(scenario.copterParams(), vc);
            SynchronizedCopter copter = new SynchronizedCopter(vc);
            copters.add(copter);
            byId.put(s.id(), copter);
            live.addSimulated(s.id(), copter, Geo.fixed(FleetBuilder.projection(scenario),
                    scenario.origin().altitude()), clock);
            UavNode node = null;
            if (fleet.params().isPresent()) {
                RealTimeRadios.Attached attached = radios.attach(s.id(), copter::truePosition);
                node = fleet.node(i, copter, attached.radio(), BeaconKeys.of(scenario, streams,
                        s.id(), control), live.events(s.id(), ProtocolListener.IGNORE));
                live.watch(s.id(), node, clock);
                runners.add(new ThreadedRunner(node, clock, attached.source()));
            }
            fleet.add(i, vc, node);
            addAgent(agents, s, copter, node, gate, i);
        }
        Physics physics = new Physics(fleet, copters, t0, gate);
        long wallStart = System.nanoTime();
        Optional<ControlEndpoint> endpoint = control.map(c -> ControlEndpoint.start(c.socket(),
                agents, clock));
        runners.forEach(ThreadedRunner::start);
        radios.drive(clock, t0, physics::done);
        boolean interrupted = physics.runUntilDone(Math.round(scenario.timeLimit() * 1e9));
        endpoint.ifPresent(ControlEndpoint::close);
        for (ThreadedRunner r : runners) {
            r.close();
        }
        radios.close(e -> {
            throw new IllegalStateException("cannot close a radio", e);
        });
        double t = fleet.recorder().seconds(clock.nanoTime());
        return fleet.close(radios.stats(t), t, wallStart, interrupted, 0);
    }

    /** Adds the control agent of UAV {@code s} (index {@code i}) when the run has control. */
    private void addAgent(List<ControlAgent> agents, UavSetup s, SynchronizedCopter copter,
            UavNode node, StartGate gate, int i) {
        control.ifPresent(c -> agents.add(new ControlAgent(new AgentSetup(s.id(), copter,
                Optional.ofNullable(node), s.flightPlan(), gate.hooks(i, s.startDelay()),
                !c.waitStart(), c.software(), Optional.of(FleetBuilder.projection(scenario))),
                c.security(), c.socket(), clock,
                InstantSource.system())));
    }

    /** The physics thread's work: motion, telemetry, take-offs, the collision monitor. */
    private final class Physics {
        private final FleetWiring fleet;
        private final List<SimUav> uavs;
        private final List<SynchronizedCopter> copters;
        private final RunRecorder recorder;
        private final StartGate gate;
        private final long[] nextTelemetry;
        private final boolean[] started;
        private final boolean[] flown;
        private volatile boolean done;

        Physics(FleetWiring fleet, List<SynchronizedCopter> copters, long t0, StartGate gate) {
            this.fleet = fleet;
            this.uavs = fleet.uavs();
            this.copters = copters;
            this.recorder = fleet.recorder();
            this.gate = gate;
            this.nextTelemetry = new long[uavs.size()];
            this.started = new boolean[uavs.size()];
            this.flown = new boolean[uavs.size()];
            for (int i = 0; i < nextTelemetry.length; i++) {
                // Stagger the 4 Hz samples over the period, as flight controllers are not
                // synchronised.
                nextTelemetry[i] = t0 + (250_000_000L * i) / Math.max(1, uavs.size());
            }
        }

        /** Tells whether the run is over: the channel's thread stops then. */
        boolean done() {
            return done;
        }

        /** Runs until every UAV finished, the time limit, or an interruption (true). */
        boolean runUntilDone(long limitNanos) {
            int n = uavs.size();
            long last = clock.nanoTime();
            long nextMonitor = last + MONITOR_PERIOD;
            long nextPoll = last + 1_000_000_000L;
            while (true) {
                long now = clock.nanoTime();
                double dt = Math.min(0.1, Math.max(1e-6, (now - last) / 1e9));
                last = now;
                for (int i = 0; i < n; i++) {
                    SimUav u = uavs.get(i);
                    SynchronizedCopter c = copters.get(i);
                    if (!started[i] && gate.mayTakeOff(i, now,
                            Math.round(u.setup().startDelay() * 1e9))) {
                        started[i] = true;
                        c.setSpeed(u.setup().speed());
                        c.arm();
                        if (u.setup().guidedTakeoff().isPresent()) {
                            c.takeoffThenMission(u.setup().copterMission().home().z()
                                    + u.setup().guidedTakeoff().getAsDouble());
                        } else {
                            c.startMission();
                        }
                        u.tookOff(recorder.seconds(now));
                        recorder.record(now, u.id(), "takeoff");
                    }
                    c.advance(now, dt);
                    if (now >= nextTelemetry[i]) {
                        nextTelemetry[i] += 250_000_000L;
                        c.sampleAndDispatch(now);
                        synchronized (c) {
                            u.sample(recorder.seconds(now), options.trackEvery());
                        }
                    }
                }
                if (now >= nextMonitor) {
                    nextMonitor += MONITOR_PERIOD;
                    for (int i = 0; i < n; i++) {
                        SynchronizedCopter c = copters.get(i);
                        boolean air = c.armed() && !c.landed();
                        flown[i] |= air;
                        fleet.place(i, c.truePosition(), air, c.mode(), c.lastReachedSeq(),
                                scenario.vehicle().defaults().missionEnd());
                        SimUav u = uavs.get(i);
                        if (Double.isNaN(u.finishedAt()) && started[i] && c.finished()) {
                            u.finished(recorder.seconds(now));
                            recorder.record(now, u.id(), "finished");
                        }
                    }
                    fleet.check(now);
                }
                if (now >= nextPoll) {
                    nextPoll += 1_000_000_000L;
                    boolean all = true;
                    for (int i = 0; i < n; i++) {
                        all &= !Double.isNaN(uavs.get(i).finishedAt()) || grounded(i);
                    }
                    long from = gate.firstStart().orElse(now);
                    if (all || now - from >= limitNanos) {
                        done = true;
                        return false;
                    }
                    if (options.interrupted().getAsBoolean()) {
                        done = true;
                        return true;
                    }
                    // Time and flying UAVs since the first start: nothing flies before it.
                    double s = gate.firstStart().isPresent() ? (now - from) / 1e9 : 0;
                    int airborne = 0;
                    for (int i = 0; i < n; i++) {
                        airborne += started[i] && Double.isNaN(uavs.get(i).finishedAt())
                                && !grounded(i) ? 1 : 0;
                    }
                    int flying = airborne;
                    fleet.progress(s, 1.0, flying);
                }
                sleepUntil(now + PHYSICS_PERIOD);
            }
        }

        /**
         * Tells whether UAV {@code i} is back on the ground, disarmed, after flying: with a
         * companion, which may land a UAV short of its mission, that ends its part of the run.
         */
        private boolean grounded(int i) {
            if (control.isEmpty() || !flown[i]) {
                return false;
            }
            SynchronizedCopter c = copters.get(i);
            return c.landed() && !c.armed();
        }
    }

    private void sleepUntil(long when) {
        long wait = when - clock.nanoTime();
        if (wait > 0) {
            try {
                TimeUnit.NANOSECONDS.sleep(wait);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }
}
