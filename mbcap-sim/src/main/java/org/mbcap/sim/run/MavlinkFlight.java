package org.mbcap.sim.run;

import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeoutException;
import java.util.function.Consumer;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.mission.Mission;
import org.mbcap.runtime.Clock;
import org.mbcap.runtime.ThreadedRunner;
import org.mbcap.sim.copter.VirtualCopter;
import org.mbcap.sim.export.TrackPoint;
import org.mbcap.sim.fleet.RunRecorder;
import org.mbcap.sim.fleet.SimUav;
import org.mbcap.sim.sitl.SitlCopter;
import org.mbcap.sim.world.UavSetup;
import org.mbcap.uav.FlightEnd;
import org.mbcap.uav.FlightSteps;
import org.mbcap.uav.mavlink.AutopilotClock;
import org.mbcap.uav.mavlink.CopterEventRecord;
import org.mbcap.uav.mavlink.CopterStats;
import org.mbcap.uav.mavlink.LinkSpecParser;
import org.mbcap.uav.mavlink.MavlinkCopter;
import org.mbcap.uav.mavlink.MavlinkCopterConfig;
import org.mbcap.uav.mavlink.MissionItems;
import org.mbcap.uav.mavlink.UploadReport;

/**
 * One UAV of a {@link ViaMavlinkSimulation}: its MAVLink driver on the copter's TCP port, its
 * protocol node's runner, and the thread that flies the deployment jar's steps ({@link
 * FlightSteps}): connected, mission upload, the autopilot can fly, wait for the release, take
 * off (arming retried while the autopilot starts up), fly until landed. Every copter event
 * (STATUSTEXT, link, mode, command) goes to the run's events.jsonl; a UAV that could not fly
 * is recorded as such, with its reason ({@link SimUav#failed}); its autopilot's clock feeds
 * the run's speed-up measure.
 */
final class MavlinkFlight {

    /** Where a copter truly is, what it does, and whether it is in the air. */
    record Truth(UtmPoint position, boolean air, FlightMode mode, int lastReachedSeq) {
    }

    /** The run's stop flag, shared by every flight. */
    static final class RunStop {
        private volatile boolean requested;
        private volatile String reason = "the end of the run";

        boolean requested() {
            return requested;
        }

        String reason() {
            return reason;
        }

        void request(String why) {
            reason = why;
            requested = true;
        }
    }

    private final int trackEvery;
    private final RunStop stop;
    private final Consumer<String> log;
    private final double startupTimeout;
    private final AutopilotClock meter;

    private final UavSetup setup;
    private final Mission mission;
    private final Clock clock;
    private final Optional<SitlCopter> sitl;
    private final MavlinkCopter copter;
    private final int port;
    private Thread flightThread;
    private SimUav uav;
    private ThreadedRunner runner;
    private volatile String failure;
    private volatile boolean unreachable;
    private volatile boolean ended;
    private volatile boolean flown;
    private volatile boolean landed;
    private RunRecorder recorder;

    MavlinkFlight(int index, UavSetup setup, Mission mission,
            ViaMavlinkSimulation.Autopilots autopilots, Clock clock, UtmProjection projection,
            int trackEvery, RunStop stop,
            Consumer<String> log, double startupTimeout) {
        this.trackEvery = trackEvery;
        this.stop = stop;
        this.log = log;
        this.startupTimeout = startupTimeout;
        this.meter = autopilots.meter();
        this.setup = setup;
        this.mission = mission;
        this.clock = clock;
        this.sitl = autopilots.copter(index);
        MavlinkCopterConfig config = MavlinkCopterConfig.DEFAULTS.withProjection(
                projection);
        this.copter = new MavlinkCopter(LinkSpecParser.parse("tcp:127.0.0.1:"
                + autopilots.port(index)), config, clock);
        this.port = autopilots.port(index);
    }

    UavSetup setup() {
        return setup;
    }

    MavlinkCopter copter() {
        return copter;
    }

    /** Sets what records the UAV and, with a protocol, the runner of its node. */
    void attach(SimUav recorded, ThreadedRunner nodeRunner) {
        this.uav = recorded;
        this.runner = nodeRunner;
    }

    SimUav uav() {
        return uav;
    }

    Optional<ThreadedRunner> runner() {
        return Optional.ofNullable(runner);
    }

    /** Returns why the flight failed, or null. */
    String failure() {
        return failure;
    }

    /** Tells whether the copter never answered (no heartbeat within the start-up timeout). */
    boolean unreachable() {
        return unreachable;
    }

    /** Tells whether the flight's steps are over (landed, failed or stopped). */
    boolean ended() {
        return ended;
    }

    VirtualCopter model() {
        return sitl.map(SitlCopter::model).orElse(null);
    }

    void start(CountDownLatch ready, long[] release, RunRecorder runRecorder) {
        this.recorder = runRecorder;
        long id = setup.id();
        copter.addEventListener(e -> CopterEventRecord.write(e,
                (t, event, fields) -> runRecorder.record(t, id, event, fields)));
        copter.addAutopilotTimeListener(ms -> meter.onAutopilotTime(id, ms));
        copter.start();
        flightThread = new Thread(() -> {
            try {
                fly(ready, release);
            } catch (RuntimeException e) {
                fail("internal error: " + e);
            } finally {
                ended = true;
                ready.countDown();  // ready or not, the run need not wait for it
            }
        }, "uav-" + setup.id() + "-flight");
        flightThread.setDaemon(true);
        flightThread.start();
    }

    private void fly(CountDownLatch ready, long[] release) {
        String who = "UAV " + setup.id() + ": ";
        FlightSteps steps = new FlightSteps(clock, line -> log.accept(who + line),
                stop::requested, stop::reason, stop::request);
        Optional<String> notReady = steps.awaitConnected(copter, startupTimeout);
        if (notReady.isPresent()) {
            if (stop.requested()) {
                return;
            }
            if (copter.stats().heartbeats() == 0) {
                unreachable = true;  // the run cannot reach its copter: it says so, exit 4
                failure = notReady.get();
                return;
            }
            fail(notReady.get());
            return;
        }
        GeoPoint home = copter.home().orElseThrow();
        try {
            UploadReport r = steps.get(copter.uploadMission(MissionItems.forUpload(mission,
                    home)), 60);
            log.accept(String.format(Locale.ROOT, "%smission uploaded: %d items "
                    + "(home included) in %.1f s", who, r.items(), r.seconds()));
        } catch (ExecutionException | TimeoutException e) {
            if (!stop.requested()) {
                fail("mission upload failed: " + FlightSteps.reason(e));
            }
            return;
        }
        // A real autopilot is not ready when it answers: ArduCopter 3.5.7 has no position
        // estimate for about 40 s (arducopter-measured.md §7); the fleet starts together.
        Optional<String> cannotFly = steps.awaitCanFly(copter, startupTimeout);
        if (cannotFly.isPresent()) {
            if (!stop.requested()) {
                fail(cannotFly.get());
            }
            return;
        }
        ready.countDown();
        long delay = Math.round(setup.startDelay() * 1e9);
        if (!steps.await(() -> {
            synchronized (release) {
                return release[0] != 0 && clock.nanoTime() >= release[0] + delay;
            }
        }, 0, () -> { })) {
            return;
        }
        long now = clock.nanoTime();
        uav.tookOff(recorder.seconds(now));
        recorder.record(now, setup.id(), "takeoff");
        double altitude = FlightSteps.takeoffAltitude(mission, setup.flightPlan(),
                setup.guidedTakeoff().isPresent()
                        ? Optional.of(setup.guidedTakeoff().getAsDouble()) : Optional.empty());
        Optional<String> failed = steps.takeOff(copter, altitude, setup.speed(),
                startupTimeout);
        if (failed.isPresent()) {
            if (!stop.requested()) {
                fail(failed.get());
            }
            return;
        }
        flown = true;
        // The scenario's "end" is in the mission already: a mission that ends in the air holds.
        FlightSteps.Outcome end = steps.flyUntilLanded(copter, mission, setup.flightPlan(),
                FlightEnd.HOLD);
        if (end.end() == FlightSteps.End.LANDED) {
            landed = true;
            uav.finished(recorder.seconds(end.timeNanos()));
            recorder.record(end.timeNanos(), setup.id(), "finished");
            log.accept(who + "landed and disarmed");
        } else if (end.end() == FlightSteps.End.FAILED) {
            fail(end.reason());
        }
    }

    /** Records that the UAV could not fly: the summary, metrics.json and events.jsonl. */
    private void fail(String why) {
        if (failure != null) {
            return;
        }
        failure = why;
        if (uav != null) {
            uav.failed(why);
        }
        recorder.record(clock.nanoTime(), setup.id(), "flight_failed", "reason", why);
        log.accept("UAV " + setup.id() + ": could not fly: " + why);
    }

    /**
     * At the end of the run: a UAV that took off, has not landed and has no link to its
     * autopilot lost it (a UAV still flying at the time limit did not).
     */
    void checkLinkAtTheEnd() {
        if (flown && !landed && failure == null && !copter.linkUp()) {
            String why = copter.lastLinkError();
            fail("lost its autopilot: no heartbeat at the end of the run"
                    + (why.isEmpty() ? "" : " (" + why + ")"));
        }
    }


    /** Reads the ground truth: the in-process copter's, else the telemetry. */
    Truth truth() {
        if (sitl.isPresent()) {
            SitlCopter c = sitl.get();
            synchronized (c) {
                VirtualCopter m = c.model();
                return new Truth(m.truePosition(), m.armed() && !m.landed(), m.mode(),
                        m.lastReachedSeq());
            }
        }
        Optional<Telemetry> t = copter.telemetry();
        UtmPoint p = t.map(Telemetry::position).orElse(setup.plannedPath().get(0));
        return new Truth(p, copter.armed() && p.z() > 0.5, copter.mode(),
                copter.lastReachedSeq());
    }

    void sample(double t) {
        if (uav == null) {
            return;
        }
        if (sitl.isPresent()) {
            synchronized (sitl.get()) {
                uav.sample(t, trackEvery);
            }
            return;
        }
        Optional<Telemetry> tm = copter.telemetry();
        if (tm.isPresent() && (flown || copter.armed())) {
            Telemetry x = tm.get();
            uav.addTrackPoint(new TrackPoint(t, x.position(), x.heading(), x.groundSpeed(),
                    x.verticalSpeed()));
        }
    }

    void join() {
        if (flightThread == null) {
            return;
        }
        try {
            flightThread.join(5000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** Closes the MAVLink driver; returns a line about its link. */
    String closeCopter() {
        CopterStats s = copter.stats();
        copter.close();
        return String.format(Locale.ROOT, "UAV %d on tcp:127.0.0.1:%d: %d heartbeats, "
                + "%d link losses, %d mode retries, %d command resends, %d MAVLink "
                + "messages%s", setup.id(), port, s.heartbeats(), s.linkLosses(),
                s.modeRetries(), s.commandResends(), s.link().messagesReceived(),
                failure == null ? "" : "; failed: " + failure);
    }
}
