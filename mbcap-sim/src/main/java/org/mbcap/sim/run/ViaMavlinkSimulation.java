package org.mbcap.sim.run;

import java.io.IOException;
import java.net.InetAddress;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.function.IntFunction;
import java.util.function.IntUnaryOperator;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.mission.Mission;
import org.mbcap.protocol.ProtocolListener;
import org.mbcap.runtime.Clock;
import org.mbcap.runtime.ThreadedRunner;
import org.mbcap.runtime.UavNode;
import org.mbcap.sim.copter.MissionEnd;
import org.mbcap.sim.fleet.BeaconKeys;
import org.mbcap.sim.fleet.FleetBuilder;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.UavSpec;
import org.mbcap.sim.sitl.GeoFrame;
import org.mbcap.sim.sitl.HomeLocation;
import org.mbcap.sim.sitl.SitlCopter;
import org.mbcap.sim.sitl.SitlOptions;
import org.mbcap.sim.sitl.SitlProcesses;
import org.mbcap.sim.sitl.SitlServer;
import org.mbcap.sim.world.UavSetup;
import org.mbcap.uav.FlightSteps;
import org.mbcap.uav.mavlink.AutopilotClock;
import org.mbcap.uav.mavlink.MavlinkCopter;
import org.mbcap.uav.mavlink.gcs.Geo;
import org.mbcap.uav.mavlink.gcs.LiveFleet;

/**
 * A scenario flown the ArduSim way (docs/via-mavlink.md): every UAV's protocol node drives a
 * {@link MavlinkCopter} over TCP to a copter of its own, either a virtual copter of an
 * in-process {@link SitlServer} (port 5760 + 10·i, booted at the UAV's start position) or a
 * real {@code arducopter} SITL process ({@link SitlProcesses}). The mission goes up over
 * MAVLink and the UAV takes off and flies in AUTO by the deployment jar's own steps ({@link
 * FlightSteps}); the node runs on its three {@link ThreadedRunner} threads. Beacons travel
 * over the simulated channel or real loopback UDP. The collision monitor and the tracks read
 * the in-process copters' true state; real SITL processes only tell their telemetry, so then
 * the telemetry is the ground truth. Everything runs on the vehicles' clock, so every period
 * and timeout keeps its meaning in vehicle time: the in-process copters' clock, the wall sped
 * up {@link ViaMavlinkOptions#speedup()} times; with real SITL processes the autopilots' own
 * clocks ({@link AutopilotClock}: the rate their time_boot_ms runs at, which a busy machine
 * keeps below the speed-up asked for). Either way the rate the autopilots' clocks really ran
 * at is measured and reported ({@link SimulationResult#pace()}).
 *
 * <p>Each UAV waits for its autopilot to be ready and able to fly (a real ArduCopter 3.5.7
 * takes about 41 s), then the fleet is released together. A UAV that could not fly (not
 * ready, not armed within the start-up timeout, a failed upload, a reboot or a lost autopilot
 * in flight) is recorded with its reason and the others fly on; one whose copter never
 * answered at all stops the run as unreachable.
 */
public final class ViaMavlinkSimulation {

    private static final long MONITOR_PERIOD = FleetWiring.MONITOR_PERIOD;
    private static final long SAMPLE_PERIOD = 250_000_000L;
    private static final long POLL_PERIOD = 1_000_000_000L;

    private final Scenario scenario;
    private final RunOptions options;
    private final boolean udp;
    private final int udpPort;
    private final ViaMavlinkOptions via;
    private final List<String> linkReports = new ArrayList<>();
    private final MavlinkFlight.RunStop stop = new MavlinkFlight.RunStop();
    private LiveFleet live = LiveFleet.NONE;

    /** Prepares the run; {@code udp} sends beacons over real loopback UDP. */
    public ViaMavlinkSimulation(Scenario scenario, RunOptions options, boolean udp,
            ViaMavlinkOptions via) {
        this(scenario, options, udp, 0, via);
    }

    /** Prepares the run as above, its UDP beacons on {@code udpPort} (0: a free port). */
    public ViaMavlinkSimulation(Scenario scenario, RunOptions options, boolean udp, int udpPort,
            ViaMavlinkOptions via) {
        this.scenario = scenario;
        this.options = options;
        this.udp = udp;
        this.udpPort = udpPort;
        this.via = via;
    }

    /**
     * Returns the copters' homes, one per UAV in order of id: where each UAV's mission starts
     * (as in the fast-time run), at the scenario's reference altitude.
     *
     * @throws IllegalArgumentException if the scenario cannot be flown over MAVLink
     */
    public static List<HomeLocation> homes(Scenario scenario) {
        if (scenario.randomFleet().isPresent()) {
            throw new IllegalArgumentException("--via-mavlink flies listed UAVs with missions; "
                    + "this scenario has a random fleet");
        }
        UtmProjection projection = FleetBuilder.projection(scenario);
        double reference = scenario.origin().altitude();
        List<UavSpec> specs = new ArrayList<>(scenario.uavs());
        specs.sort((a, b) -> Long.compare(a.id(), b.id()));
        List<HomeLocation> homes = new ArrayList<>();
        for (UavSpec u : specs) {
            Mission m = u.mission();
            GeoPoint h = m.home().orElse(m.items().get(0).position());
            double alt = m.home().map(GeoPoint::altitude).orElse(reference);
            if (Math.abs(alt - reference) > 1e-6) {
                throw new IllegalArgumentException("--via-mavlink needs every home at the "
                        + "scenario's reference altitude (" + reference + " m); UAV " + u.id()
                        + "'s is at " + alt + " m");
            }
            homes.add(new HomeLocation(h.latitudeDeg(), h.longitudeDeg(), alt, 0));
        }
        UtmProjection sitl = new GeoFrame(homes.get(0)).projection();
        if (sitl.zone() != projection.zone() || sitl.north() != projection.north()) {
            throw new IllegalArgumentException("--via-mavlink needs UAV " + specs.get(0).id()
                    + "'s home in the scenario origin's " + projection);
        }
        return homes;
    }

    /** Shows the fleet to ground stations and logs its links, as {@code fleet} says. */
    public ViaMavlinkSimulation showTo(LiveFleet fleet) {
        this.live = fleet;
        return this;
    }

    /** Returns one line per UAV on its MAVLink link, after {@link #run()}. */
    public synchronized List<String> linkReports() {
        return List.copyOf(linkReports);
    }

    /**
     * Flies the scenario and returns the result.
     *
     * @throws IOException if the copters cannot be started or reached, or a UAV never got
     *     ready (no heartbeat, home or fix, or a failed mission upload)
     */
    public SimulationResult run() throws IOException {
        List<HomeLocation> homes = homes(scenario);
        Autopilots autopilots = via.sitlBinary().isPresent() ? processes(homes)
                : inProcess(homes);
        try {
            return fly(autopilots);
        } finally {
            stop.request("the end of the run");
            autopilots.close();
        }
    }

    private Autopilots inProcess(List<HomeLocation> homes) throws IOException {
        List<Long> ids = scenario.uavs().stream().map(UavSpec::id).sorted().toList();
        Set<Integer> unarmable = new TreeSet<>();
        for (long id : via.unarmable()) {
            if (!ids.contains(id)) {
                throw new IllegalArgumentException("--unarmable " + id + ": the scenario has "
                        + "no such UAV (" + ids + ")");
            }
            unarmable.add(ids.indexOf(id));
        }
        SitlServer server = SitlServer.start(new SitlOptions(homes.size(), homes, 0,
                via.speedup(), InetAddress.getLoopbackAddress(), via.basePort(), via.log())
                .withFirmware(via.firmware(), via.bootScale()).withUnarmable(unarmable),
                Clock.system());
        return new Autopilots(server.clock(), new AutopilotClock(Clock.system(), via.speedup()),
                i -> server.port(i), i -> Optional.of(server.copter(i)), server::close,
                "in-process SITL copters (" + via.firmware().id() + ")");
    }

    private Autopilots processes(List<HomeLocation> homes) throws IOException {
        SitlProcesses p = SitlProcesses.start(via.sitlBinary().orElseThrow(), homes,
                via.speedup(), via.sitlDefaults(), via.workDir(),
                SitlProcesses.firstInstance(via.basePort()));
        for (int i = 0; i < homes.size(); i++) {
            via.log().accept("SITL instance " + (SitlProcesses.firstInstance(via.basePort())
                    + i) + " (pid " + p.pids().get(i) + "): "
                    + String.join(" ", p.command(i)));
        }
        // The processes keep what time they can: the run follows their clocks, not the asked.
        AutopilotClock clock = new AutopilotClock(Clock.system(), via.speedup());
        return new Autopilots(clock, clock, p::port, i -> Optional.empty(), p::close,
                "arducopter SITL processes");
    }

    private SimulationResult fly(Autopilots autopilots) throws IOException {
        Clock clock = autopilots.clock;
        long t0 = clock.nanoTime();
        Map<Long, MavlinkFlight> byId = new HashMap<>();
        FleetWiring fleet = new FleetWiring(scenario, options, t0,
                u -> byId.get(u.id()).truth().position());
        List<UavSetup> setups = fleet.setups();
        Map<Long, UavSpec> specs = new HashMap<>();
        scenario.uavs().forEach(u -> specs.put(u.id(), u));
        List<MavlinkFlight> flights = new ArrayList<>();
        RealTimeRadios radios = new RealTimeRadios(udp, udpPort, scenario.channel(),
                fleet.streams());
        StringBuilder ports = new StringBuilder();
        for (int i = 0; i < setups.size(); i++) {
            UavSetup s = setups.get(i);
            MavlinkFlight f = new MavlinkFlight(i, s, specs.get(s.id()).mission(), autopilots,
                    clock, FleetBuilder.projection(scenario), options.trackEvery(), stop,
                    via.log(), via.startupTimeout());
            flights.add(f);
            byId.put(s.id(), f);
            live.addMavlink(s.id(), f.copter(), Geo.fixed(FleetBuilder.projection(scenario),
                    scenario.origin().altitude()), false);
            ports.append(i == 0 ? "" : ", ").append("UAV ").append(s.id()).append(" on tcp:")
                    .append("127.0.0.1:").append(autopilots.port(i));
        }
        via.log().accept(String.format(Locale.ROOT, "via MAVLink (real time%s): %s; %s",
                via.speedup() == 1 ? "" : ", " + via.speedup() + "x", autopilots.description,
                ports));
        List<ThreadedRunner> runners = new ArrayList<>();
        long wallStart = System.nanoTime();
        boolean interrupted = false;
        try {
            for (int i = 0; i < flights.size(); i++) {
                MavlinkFlight f = flights.get(i);
                if (fleet.params().isEmpty()) {
                    f.attach(fleet.add(i, f.model(), null), null);
                    continue;
                }
                RealTimeRadios.Attached attached = radios.attach(f.setup().id(),
                        () -> f.truth().position());
                UavNode node = fleet.node(i, f.copter(), attached.radio(),
                        BeaconKeys.of(scenario, fleet.streams(), f.setup().id()),
                        live.events(f.setup().id(), ProtocolListener.IGNORE));
                live.watch(f.setup().id(), node, clock);
                f.attach(fleet.add(i, f.model(), node), new ThreadedRunner(node, clock,
                        attached.source()));
            }
            CountDownLatch ready = new CountDownLatch(flights.size());
            long[] release = {0};
            for (MavlinkFlight f : flights) {
                f.start(ready, release, fleet.recorder());
            }
            radios.drive(clock, t0, stop::requested);
            interrupted = awaitReady(flights, ready);
            if (!interrupted) {
                synchronized (release) {
                    release[0] = clock.nanoTime();
                }
                for (MavlinkFlight f : flights) {
                    if (f.failure() == null) {  // a UAV that cannot fly sends no beacons
                        f.runner().ifPresent(r -> {
                            r.start();
                            runners.add(r);
                        });
                    }
                }
                interrupted = watch(flights, fleet, clock, release[0]);
            }
        } finally {
            stop.request("the end of the run");
            for (ThreadedRunner r : runners) {
                r.close();
            }
            for (MavlinkFlight f : flights) {
                f.join();
            }
            if (!interrupted) {
                for (MavlinkFlight f : flights) {
                    f.checkLinkAtTheEnd();
                }
            }
            radios.close(e -> via.log().accept("cannot close a radio: " + e.getMessage()));
            for (MavlinkFlight f : flights) {
                report(f.closeCopter());
            }
        }
        double t = fleet.recorder().seconds(clock.nanoTime());
        return fleet.close(radios.stats(t), t, wallStart, interrupted, 0)
                .withPace(pace(autopilots));
    }

    /** What the autopilots' clocks really ran at, against the speed-up asked for. */
    private SimulationResult.Pace pace(Autopilots autopilots) {
        Map<Long, Double> perUav = new TreeMap<>();
        autopilots.meter.measuredRates().forEach((id, rate) -> perUav.put((Long) id, rate));
        double achieved = autopilots.meter.measuredRate().orElse(Double.NaN);
        return new SimulationResult.Pace(via.speedup(), achieved, perUav,
                autopilots.clock == autopilots.meter);
    }

    /**
     * Waits until every UAV is ready to take off or could not be (each flight waits for its
     * own autopilot, up to the start-up timeout); true if interrupted.
     *
     * @throws IOException if a copter never answered: the run cannot reach it
     */
    private boolean awaitReady(List<MavlinkFlight> flights, CountDownLatch ready)
            throws IOException {
        try {
            while (!ready.await(50, TimeUnit.MILLISECONDS)) {
                if (options.interrupted().getAsBoolean()) {
                    return true;
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return true;
        }
        for (MavlinkFlight f : flights) {
            if (f.unreachable()) {
                throw new IOException("UAV " + f.setup().id() + ": " + f.failure());
            }
        }
        return options.interrupted().getAsBoolean();
    }

    /** The monitor loop: tracks, collisions, the end of the run; true if interrupted. */
    private boolean watch(List<MavlinkFlight> flights, FleetWiring fleet, Clock clock,
            long release) {
        int n = flights.size();
        long limit = Math.round(scenario.timeLimit() * 1e9);
        long nextMonitor = clock.nanoTime();
        long nextSample = nextMonitor;
        long nextPoll = nextMonitor + POLL_PERIOD;
        while (true) {
            long now = clock.nanoTime();
            if (now >= nextSample) {
                nextSample += SAMPLE_PERIOD;
                for (MavlinkFlight f : flights) {
                    f.sample(fleet.recorder().seconds(now));
                }
            }
            if (now >= nextMonitor) {
                nextMonitor += MONITOR_PERIOD;
                for (int i = 0; i < n; i++) {
                    MavlinkFlight.Truth s = flights.get(i).truth();
                    // A real autopilot holds at a mission's end unless the mission lands.
                    fleet.place(i, s.position(), s.air(), s.mode(), s.lastReachedSeq(),
                            MissionEnd.HOLD);
                }
                fleet.check(now);
            }
            if (now >= nextPoll) {
                nextPoll += POLL_PERIOD;
                if (flights.stream().allMatch(MavlinkFlight::ended) || now - release >= limit) {
                    return false;
                }
                if (options.interrupted().getAsBoolean()) {
                    stop.request("an interruption");
                    return true;
                }
                fleet.progress(fleet.recorder().seconds(now), via.speedup(),
                        (int) flights.stream().filter(f -> !f.ended()).count());
            }
            long next = Math.min(nextSample, Math.min(nextMonitor, nextPoll));
            sleepWall(Math.max(1, clock.wallNanos(next - clock.nanoTime()) / 1_000_000));
        }
    }

    private synchronized void report(String line) {
        linkReports.add(line);
    }

    /** Where the copters' autopilots are and how to reach them. */
    static final class Autopilots implements AutoCloseable {
        private final Clock clock;
        private final AutopilotClock meter;
        private final IntUnaryOperator ports;
        private final IntFunction<Optional<SitlCopter>> copters;
        private final Runnable closer;
        private final String description;

        /**
         * The copters: their run clock, the measure of their autopilots' clocks (the run
         * clock itself when the run follows them), ports, in-process copters, a closer.
         */
        Autopilots(Clock clock, AutopilotClock meter, IntUnaryOperator ports,
                IntFunction<Optional<SitlCopter>> copters, Runnable closer,
                String description) {
            this.clock = clock;
            this.meter = meter;
            this.ports = ports;
            this.copters = copters;
            this.closer = closer;
            this.description = description;
        }

        int port(int i) {
            return ports.applyAsInt(i);
        }

        AutopilotClock meter() {
            return meter;
        }

        Optional<SitlCopter> copter(int i) {
            return copters.apply(i);
        }

        @Override
        public void close() {
            closer.run();
        }
    }

    private static void sleepWall(long millis) {
        try {
            Thread.sleep(millis);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
