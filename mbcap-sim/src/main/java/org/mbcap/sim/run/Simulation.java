package org.mbcap.sim.run;

import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Consumer;
import java.util.random.RandomGenerator;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.DecodeResult;
import org.mbcap.beacon.HeardBeacon;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.copter.Copter;
import org.mbcap.geo.UtmPoint;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.runtime.Listener;
import org.mbcap.runtime.UavNode;
import org.mbcap.sim.copter.CopterConfig;
import org.mbcap.sim.copter.LinkOutageCopter;
import org.mbcap.sim.copter.VehicleProfile;
import org.mbcap.sim.copter.VirtualCopter;
import org.mbcap.sim.engine.EventScheduler;
import org.mbcap.sim.engine.Phase;
import org.mbcap.sim.engine.RandomStreams;
import org.mbcap.sim.faults.FaultInjector;
import org.mbcap.sim.fleet.BeaconKeys;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.radio.Channel;
import org.mbcap.sim.radio.Endpoint;
import org.mbcap.sim.scenario.CopterParams;
import org.mbcap.sim.scenario.FaultSpec;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.world.UavSetup;

/**
 * A fast-time run of one scenario (ARCHITECTURE.md, "Data through the system"): virtual
 * copters, the protocol nodes and the channel, driven by one {@link EventScheduler} on a
 * virtual clock. Physics steps, telemetry at 4 Hz, beacons at 5 Hz, the state machine at 1 Hz
 * (each UAV with its own seeded phase) and the channel's deliveries are events; the collision
 * monitor watches ground truth every 100 ms. The same scenario and seed give the same run to
 * the bit. The fleet is wired by {@link FleetWiring}, as in the real-time engines; what is
 * this engine's own is the scheduler and the delivery through {@link RepeatFilter} and {@link
 * Inbox} (docs/architecture.md, "One beacon's way").
 */
public final class Simulation {

    /** Ground truth is checked for collisions this often [ns]. */
    public static final long MONITOR_PERIOD = FleetWiring.MONITOR_PERIOD;
    private static final long SECOND = 1_000_000_000L;

    private final Scenario scenario;
    private final RunOptions options;
    private final EventScheduler scheduler = new EventScheduler(0);
    private final FleetWiring fleet;
    private final RandomStreams streams;
    private final List<SimUav> uavs;
    private final Map<Long, SimUav> byId = new HashMap<>();
    private final Channel channel;
    private final BeaconCodec codec;
    private final RepeatFilter repeats;
    private final Inbox inbox;
    private DecodeResult lastDecoded;
    private long lastArrival;
    private HeardBeacon lastHeard;
    private Inbox.Copy lastRejected;
    private final FaultInjector faults;
    private final boolean faulty;
    private int[] takers = new int[16];
    /** Whether frames reach the inboxes through {@link #takeFrame}, a fleet-wide pass. */
    private final boolean batched;
    private int flying;
    private boolean interrupted;
    private long wallStart;
    private long lastProgress;

    /** Prepares a run of {@code scenario}; {@link #run()} flies it. */
    public Simulation(Scenario scenario, RunOptions options) {
        this.scenario = scenario;
        this.options = options;
        this.fleet = new FleetWiring(scenario, options, 0, u -> u.copter().truePosition());
        this.streams = fleet.streams();
        this.uavs = fleet.uavs();
        MbcapParams params = fleet.params().orElse(null);
        this.codec = params == null ? null : new BeaconCodec(params.pointEncoding());
        this.repeats = codec == null ? null : new RepeatFilter(codec);
        this.channel = new Channel(scenario.channel(), scheduler, streams);
        List<UavSetup> setups = fleet.setups();
        this.inbox = new Inbox(setups.size());
        this.faults = new FaultInjector(scenario.faults(), fleet.ids(), streams);
        this.faulty = !scenario.faults().isNone();
        boolean anyVerifies = false;
        int attached = 0;
        for (int i = 0; i < setups.size(); i++) {
            UavSetup s = setups.get(i);
            VehicleProfile vehicle = scenario.vehicle();
            CopterConfig config = vehicle.defaults().withWpSpeed(s.speed());
            VirtualCopter copter = new VirtualCopter(s.id(), vehicle, config, s.copterMission(),
                    scenario.wind(), scenario.gpsError(), streams.stream("gps", s.id()), 0);
            CopterParams.apply(scenario.copterParams(), copter);
            SimUav uav;
            if (params != null && !faults.nonCooperative(s.id())) {
                int index = i;
                long id = s.id();
                Copter seen = scenario.faults().linkDrop().filter(o -> o.uav() == id).isPresent()
                        ? new LinkOutageCopter(copter, () -> faults.linkUp(id, scheduler.now()))
                        : copter;
                UavNode node = fleet.node(i, seen, (d, o, l) -> {
                    if (!faulty || faults.maySend(index, scheduler.now())) {
                        uavs.get(index).radio().orElseThrow().broadcast(d, o, l);
                    }
                }, BeaconKeys.of(scenario, streams, s.id()), faults::onProtocolEvent);
                uav = fleet.add(i, copter, node);
                UavNode verifying = node.listener().verifies() ? node : null;
                anyVerifies |= verifying != null;
                attached++;
                uav.attach(channel.attach(s.id(), copter::truePosition,
                        (from, data, len, now) -> deliver(verifying, index, from, data, len,
                                now)));
            } else {
                uav = fleet.add(i, copter, null);
            }
            byId.put(s.id(), uav);
        }
        scenario.faults().spoofer().ifPresent(this::attachSpoofer);
        // Signatures are checked per receiver on arrival, and faults draw per receiver.
        // Every UAV attached in order, so a channel index is the UAV's index.
        this.batched = !faulty && !anyVerifies && repeats != null && attached == uavs.size();
        if (batched) {
            channel.deliverFramesTo(this::takeFrame);
        }
        schedule(params);
    }

    private void schedule(MbcapParams params) {
        long dtNanos = Math.round(scenario.physicsStep() * 1e9);
        double dt = dtNanos / 1e9;
        scheduler.every(dtNanos, dtNanos, Phase.PHYSICS, now -> advance(now, dt));
        for (int index = 0; index < uavs.size(); index++) {
            SimUav u = uavs.get(index);
            int k = index;
            RandomGenerator phase = streams.stream("phase", u.id());
            long start = Math.round(u.setup().startDelay() * 1e9);
            scheduler.at(start, Phase.PHYSICS, now -> takeOff(u, now));
            long telemetryPeriod = u.copter().config().telemetryPeriodNanos();
            scheduler.every(start + phase.nextLong(telemetryPeriod), telemetryPeriod,
                    Phase.TELEMETRY, now -> {
                        u.copter().sample(now);
                        u.sample(seconds(now), options.trackEvery());
                    });
            if (u.node().isPresent()) {
                UavNode node = u.node().orElseThrow();
                long beaconPeriod = params.beaconPeriodNanos();
                EventScheduler.Task beacon = now -> {
                    node.stepBeaconing(now);
                    if (options.recordBeacons()) {
                        u.recordPrediction(this::seconds);
                    }
                };
                long firstBeacon = start + phase.nextLong(beaconPeriod);
                if (params.beaconJitterNanos() > 0) {
                    jittered(firstBeacon, beaconPeriod, params.beaconJitterNanos(),
                            streams.stream("beacon-jitter", u.id()), beacon);
                } else {
                    scheduler.every(firstBeacon, beaconPeriod, Phase.BEACONING, beacon);
                }
                long checkPeriod = params.riskCheckPeriodNanos();
                Consumer<Listener> arrivals = l -> inbox.drainTo(k, l);
                scheduler.every(start + phase.nextLong(checkPeriod), checkPeriod,
                        Phase.DETECTOR, now -> {
                            node.receive(arrivals);
                            node.stepDetector(faulty ? now + faults.clockOffset(k, now) : now);
                        });
            }
        }
        scheduler.every(MONITOR_PERIOD, MONITOR_PERIOD, Phase.MONITOR, now -> {
            observe(now);
            if (now % SECOND == 0) {
                everySecond(now);
            }
        });
    }

    /**
     * Runs {@code task} in the beaconing phase at {@code first}, then each period later moved
     * by a uniform draw within ±{@code jitter} ns from {@code random} (MBCAP-e+'s beacon
     * jitter, {@link org.mbcap.protocol.PlusRules#beaconJitter}).
     */
    private void jittered(long first, long period, long jitter, RandomGenerator random,
            EventScheduler.Task task) {
        scheduler.at(first, Phase.BEACONING, new EventScheduler.Task() {
            @Override
            public void run(long now) {
                task.run(now);
                scheduler.at(now + period + random.nextLong(-jitter, jitter + 1),
                        Phase.BEACONING, this);
            }
        });
    }

    private void advance(long now, double dt) {
        for (int i = 0; i < uavs.size(); i++) {
            uavs.get(i).copter().advance(now, dt);
        }
    }

    private void takeOff(SimUav u, long now) {
        VirtualCopter c = u.copter();
        c.setSpeed(u.setup().speed());
        c.arm();
        if (u.setup().guidedTakeoff().isPresent()) {
            c.takeoffThenMission(c.mission().home().z()
                    + u.setup().guidedTakeoff().getAsDouble());
        } else {
            c.startMission();
        }
        u.tookOff(seconds(now));
        flying++;
        fleet.recorder().record(now, u.id(), "takeoff");
    }

    /**
     * A stranger on the channel (docs/security.md): it hears the target's beacons and sends
     * each straight back, unsigned, as a NORMAL beacon of UAV {@code claimId}, from a point
     * {@code ahead} metres in front of the target.
     */
    private void attachSpoofer(FaultSpec.Spoofer spoofer) {
        SimUav target = byId.get(spoofer.target());
        if (target == null || codec == null) {
            throw new IllegalArgumentException("the spoofer's target UAV " + spoofer.target()
                    + " flies no protocol in this scenario");
        }
        Endpoint[] radio = new Endpoint[1];
        VirtualCopter c = target.copter();
        radio[0] = channel.attach(spoofer.claimId(), () -> {
            UtmPoint p = c.truePosition();
            double h = Math.toRadians(c.telemetry().map(t -> t.heading()).orElse(0.0));
            return new UtmPoint(p.x() + spoofer.ahead() * Math.sin(h),
                    p.y() + spoofer.ahead() * Math.cos(h), p.z());
        }, (from, data, len, now) -> {
            if (from != spoofer.target()) {
                return;
            }
            DecodeResult heard = codec.decode(data, 0, len);
            if (heard instanceof DecodeResult.Decoded d) {
                Beacon b = d.beacon();
                byte[] forged = codec.encode(new Beacon(spoofer.claimId(), b.event(),
                        ProtocolState.NORMAL, false, -1, b.plannedSpeed(), b.speed(),
                        b.ageNanos(), b.points()));
                radio[0].broadcast(forged, 0, forged.length);
            }
        });
    }

    /** Decodes each transmission once and skips copies a receiver already holds. */
    private void deliver(UavNode verifying, int index, long from, byte[] data, int length,
            long now) {
        if (faulty && faults.lost(index, from, now)) {
            return;
        }
        if (verifying != null) {
            // Signatures and counters are checked per receiver, on arrival: no shared decode.
            long delay = faulty ? faults.deliveryDelay() : 0;
            if (delay == 0) {
                verifying.onDatagram(data, 0, length, receivedAt(index, now));
            } else {
                byte[] copy = Arrays.copyOf(data, length);
                scheduler.at(now + delay, Phase.RADIO, t -> verifying.onDatagram(copy, 0,
                        length, receivedAt(index, t)));
            }
            return;
        }
        DecodeResult copy = repeats.accept(from, data, length, index, now);
        if (copy == null) {
            return;
        }
        if (!faulty) {
            inbox.add(index, dated(copy, now));
            return;
        }
        // The receiver stamps arrivals with its own clock, which a clock jump moves.
        long delay = faults.deliveryDelay();
        if (delay == 0) {
            inbox.add(index, copy, receivedAt(index, now));
        } else {
            scheduler.at(now + delay, Phase.RADIO, t -> inbox.add(index, copy,
                    receivedAt(index, t)));
        }
    }

    /**
     * Returns {@code copy}, arrived {@code now}, as inboxes hold it: every receiver hears the
     * frame at the same instant, so it is dated once for all.
     */
    private Object dated(DecodeResult copy, long now) {
        if (copy != lastDecoded || now != lastArrival) {
            lastDecoded = copy;
            lastArrival = now;
            lastHeard = copy instanceof DecodeResult.Decoded d
                    ? HeardBeacon.received(d.beacon(), now) : null;
            lastRejected = lastHeard == null ? new Inbox.Copy(copy, now) : null;
        }
        return lastHeard != null ? lastHeard : lastRejected;
    }

    /**
     * The end of a frame, for a run without faults or signatures: the same as {@link
     * #deliver} to each receiver in turn, in one pass over them.
     */
    private void takeFrame(long from, byte[] data, int length, long now, int[] receivers,
            int count) {
        if (takers.length < count) {
            takers = new int[Math.max(count, 2 * takers.length)];
        }
        int taking = repeats.acceptAll(from, data, length, receivers, count, now, takers);
        if (taking == 0) {
            return;
        }
        Object copy = dated(repeats.lastCopy(), now);
        for (int k = 0; k < taking; k++) {
            inbox.add(takers[k], copy);
        }
    }

    /** When UAV {@code index}'s own clock says a frame arrived at {@code t}: a jump moves it. */
    private long receivedAt(int index, long t) {
        return faulty ? t + faults.clockOffset(index, t) : t;
    }

    /** Returns the fault injector of this run: what the faults did, once it has run. */
    public FaultInjector faults() {
        return faults;
    }

    /** Ground truth at {@code now}: finished UAVs, collisions. */
    private void observe(long now) {
        double t = seconds(now);
        for (int i = 0; i < uavs.size(); i++) {
            SimUav u = uavs.get(i);
            VirtualCopter c = u.copter();
            fleet.place(i, c.truePosition(), c.armed() && !c.landed(), c.mode(),
                    c.lastReachedSeq(), c.config().missionEnd());
            if (Double.isNaN(u.finishedAt()) && !Double.isNaN(u.takeoffAt()) && c.finished()) {
                u.finished(t);
                flying--;
                fleet.recorder().record(now, u.id(), "finished");
            }
        }
        fleet.check(now);
        if (faulty) {
            faults.observe(now, uavs);
        }
    }

    private void everySecond(long now) {
        boolean allDone = uavs.stream().allMatch(u -> !Double.isNaN(u.finishedAt()));
        if (allDone || options.interrupted().getAsBoolean()) {
            interrupted = !allDone;
            scheduler.stop();
            return;
        }
        if (options.progress().isPresent()) {
            long wall = System.nanoTime();
            if (wall - lastProgress > 2 * SECOND) {
                lastProgress = wall;
                double wallSeconds = (wall - wallStart) / 1e9;
                fleet.progress(seconds(now), seconds(now) / Math.max(wallSeconds, 1e-9), flying);
            }
        }
    }

    /** Flies the scenario to its end, its time limit or an interruption; returns the result. */
    public SimulationResult run() {
        wallStart = System.nanoTime();
        lastProgress = wallStart;
        scheduler.runUntil(Math.round(scenario.timeLimit() * 1e9));
        long end = scheduler.now();
        double t = seconds(end);
        for (int i = 0; i < uavs.size(); i++) {
            int index = i;
            uavs.get(i).node().ifPresent(n -> n.receive(l -> inbox.drainTo(index, l)));
        }
        return fleet.close(channel.stats(), t, wallStart, interrupted, scheduler.executed());
    }

    private double seconds(long nanos) {
        return fleet.recorder().seconds(nanos);
    }
}
