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
import org.mbcap.copter.FlightMode;
import org.mbcap.net.DatagramSource;
import org.mbcap.net.Radio;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.runtime.Clock;
import org.mbcap.runtime.ThreadedRunner;
import org.mbcap.runtime.UavNode;
import org.mbcap.sim.copter.CopterConfig;
import org.mbcap.sim.copter.SynchronizedCopter;
import org.mbcap.sim.copter.VehicleProfile;
import org.mbcap.sim.copter.VirtualCopter;
import org.mbcap.sim.engine.EventScheduler;
import org.mbcap.sim.engine.RandomStreams;
import org.mbcap.sim.fleet.BeaconKeys;
import org.mbcap.sim.fleet.FleetBuilder;
import org.mbcap.sim.fleet.RunRecorder;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.radio.Channel;
import org.mbcap.sim.scenario.ControlSettings;
import org.mbcap.sim.scenario.CopterParams;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.world.CollisionMonitor;
import org.mbcap.sim.world.LandingRule;
import org.mbcap.sim.world.UavSetup;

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
    private static final long MONITOR_PERIOD = 100_000_000L;

    private final Scenario scenario;
    private final RunOptions options;
    private final boolean udp;
    private final int udpPort;
    private final Optional<ControlSettings> control;
    private final Clock clock = Clock.system();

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

    /** Returns a UDP port free on this host now, for {@code udpPort}. */
    public static int freeUdpPort() {
        return RealTimeRadios.freePort();
    }

    /** Flies the scenario in real time and returns the result. */
    public SimulationResult run() throws IOException {
        MbcapParams params = scenario.params().orElse(null);
        RandomStreams streams = new RandomStreams(scenario.seed());
        long t0 = clock.nanoTime();
        options.eventLog().ifPresent(l -> l.rebase(t0));
        Map<Long, SynchronizedCopter> byId = new ConcurrentHashMap<>();
        RunRecorder recorder = new RunRecorder(options.eventLog(), t0,
                u -> byId.get(u.id()).truePosition());
        List<UavSetup> setups = FleetBuilder.build(scenario);
        List<SimUav> uavs = new ArrayList<>();
        List<SynchronizedCopter> copters = new ArrayList<>();
        List<ThreadedRunner> runners = new ArrayList<>();
        Object channelLock = new Object();
        EventScheduler channelClock = new EventScheduler(0);
        Channel channel = new Channel(scenario.channel(), channelClock, streams);
        RealTimeRadios radios = new RealTimeRadios(udp, udpPort, channel, channelLock);
        long[] ids = new long[setups.size()];
        StartGate gate = new StartGate(setups.size(), clock, t0,
                control.map(ControlSettings::waitStart).orElse(false));
        List<ControlAgent> agents = new ArrayList<>();
        for (int i = 0; i < setups.size(); i++) {
            UavSetup s = setups.get(i);
            ids[i] = s.id();
            VehicleProfile vehicle = scenario.vehicle();
            CopterConfig config = vehicle.defaults().withWpSpeed(s.speed());
            VirtualCopter vc = new VirtualCopter(s.id(), vehicle, config, s.copterMission(),
                    scenario.wind(), scenario.gpsError(), streams.stream("gps", s.id()), t0);
            CopterParams.apply(scenario.copterParams(), vc);
            SynchronizedCopter copter = new SynchronizedCopter(vc);
            copters.add(copter);
            byId.put(s.id(), copter);
            if (params == null) {
                uavs.add(new SimUav(s, vc, null));
                addAgent(agents, s, copter, null, gate, i);
                continue;
            }
            SimUav[] self = new SimUav[1];
            RealTimeRadios.Attached attached = radios.attach(s.id(), copter::truePosition);
            Radio radio = attached.radio();
            DatagramSource source = attached.source();
            UavNode node = new UavNode(s.id(), params, copter, radio, s.flightPlan(), s.speed(),
                    e -> recorder.onProtocolEvent(self[0], e), BeaconKeys.of(scenario, streams,
                    s.id(), control));
            self[0] = new SimUav(s, vc, node);
            uavs.add(self[0]);
            runners.add(new ThreadedRunner(node, clock, source));
            addAgent(agents, s, copter, node, gate, i);
        }
        CollisionMonitor monitor = CollisionMonitor.paper(ids);
        monitor.onClose(recorder::onCollision);
        Physics physics = new Physics(uavs, copters, monitor, recorder, t0, gate);
        Thread channelThread = new Thread(() -> driveChannel(channelClock, channelLock, t0,
                physics), "sim-channel");
        channelThread.setDaemon(true);
        long wallStart = System.nanoTime();
        Optional<ControlEndpoint> endpoint = control.map(c -> ControlEndpoint.start(c.socket(),
                agents, clock));
        runners.forEach(ThreadedRunner::start);
        if (!udp && params != null) {
            channelThread.start();
        }
        boolean interrupted = physics.runUntilDone(Math.round(scenario.timeLimit() * 1e9));
        endpoint.ifPresent(ControlEndpoint::close);
        for (ThreadedRunner r : runners) {
            r.close();
        }
        for (AutoCloseable r : radios.opened()) {
            try {
                r.close();
            } catch (Exception e) {
                throw new IllegalStateException("cannot close a radio", e);
            }
        }
        try {
            channelThread.join(1000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        double t = recorder.seconds(clock.nanoTime());
        return SimulationResult.close(scenario, uavs, monitor, radios.stats(t),
                recorder.markers(), t, wallStart, interrupted, 0);
    }

    /** Adds the control agent of UAV {@code s} (index {@code i}) when the run has control. */
    private void addAgent(List<ControlAgent> agents, UavSetup s, SynchronizedCopter copter,
            UavNode node, StartGate gate, int i) {
        control.ifPresent(c -> agents.add(new ControlAgent(new AgentSetup(s.id(), copter,
                Optional.ofNullable(node), s.flightPlan(), gate.experiment(i, s.startDelay()),
                !c.waitStart(), c.software(), Optional.of(FleetBuilder.projection(scenario))),
                c.security(), c.socket(), clock,
                InstantSource.system())));
    }

    /** The physics thread's work: motion, telemetry, take-offs, the collision monitor. */
    private final class Physics {
        private final List<SimUav> uavs;
        private final List<SynchronizedCopter> copters;
        private final CollisionMonitor monitor;
        private final RunRecorder recorder;
        private final long t0;
        private final StartGate gate;
        private final long[] nextTelemetry;
        private final boolean[] started;
        private final boolean[] flown;
        private volatile boolean done;

        Physics(List<SimUav> uavs, List<SynchronizedCopter> copters, CollisionMonitor monitor,
                RunRecorder recorder, long t0, StartGate gate) {
            this.uavs = uavs;
            this.copters = copters;
            this.monitor = monitor;
            this.recorder = recorder;
            this.t0 = t0;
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
                        UavSetup setup = uavs.get(i).setup();
                        monitor.place(i, c.truePosition(), air, LandingRule.landing(
                                c.mode() == FlightMode.LAND,
                                setup.flightPlan().isFinished(c.lastReachedSeq()),
                                LandingRule.landsAtEnd(setup.copterMission(),
                                        scenario.vehicle().defaults().missionEnd())));
                        SimUav u = uavs.get(i);
                        if (Double.isNaN(u.finishedAt()) && started[i] && c.finished()) {
                            u.finished(recorder.seconds(now));
                            recorder.record(now, u.id(), "finished");
                        }
                    }
                    monitor.check(recorder.seconds(now));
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
                    options.progress().ifPresent(p -> p.report(s, scenario.timeLimit(), 1.0,
                            (monitor.count(CollisionMonitor.Severity.SOFT, false)
                            + monitor.count(CollisionMonitor.Severity.SOFT, true)),
                            (monitor.count(CollisionMonitor.Severity.HARD, false)
                            + monitor.count(CollisionMonitor.Severity.HARD, true)), flying));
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

    /** Keeps the channel's virtual clock in step with the wall clock, 1 ms at a time. */
    private void driveChannel(EventScheduler scheduler, Object lock, long t0, Physics physics) {
        while (!physics.done) {
            synchronized (lock) {
                scheduler.runUntil(Math.max(scheduler.now(), clock.nanoTime() - t0));
            }
            sleepUntil(clock.nanoTime() + 1_000_000L);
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
