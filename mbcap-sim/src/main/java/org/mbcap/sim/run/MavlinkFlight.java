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
import org.mbcap.uav.mavlink.CopterStats;
import org.mbcap.uav.mavlink.LinkSpecParser;
import org.mbcap.uav.mavlink.MavlinkCopter;
import org.mbcap.uav.mavlink.MavlinkCopterConfig;
import org.mbcap.uav.mavlink.MissionItems;
import org.mbcap.uav.mavlink.UploadReport;

/**
 * One UAV of a {@link ViaMavlinkSimulation}: its MAVLink driver on the copter's TCP port, its
 * protocol node's runner, and the thread that flies the deployment jar's steps ({@link
 * FlightSteps}): ready, mission upload, wait for the release, take off, fly until landed.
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
    private volatile boolean ended;
    private volatile boolean flown;

    MavlinkFlight(int index, UavSetup setup, Mission mission, ViaMavlinkSimulation.Fleet fleet,
            Clock clock, UtmProjection projection, int trackEvery, RunStop stop,
            Consumer<String> log) {
        this.trackEvery = trackEvery;
        this.stop = stop;
        this.log = log;
        this.setup = setup;
        this.mission = mission;
        this.clock = clock;
        this.sitl = fleet.copter(index);
        MavlinkCopterConfig config = MavlinkCopterConfig.DEFAULTS.withProjection(
                projection);
        this.copter = new MavlinkCopter(LinkSpecParser.parse("tcp:127.0.0.1:"
                + fleet.port(index)), config, clock);
        this.port = fleet.port(index);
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

    /** Tells whether the flight's steps are over (landed, failed or stopped). */
    boolean ended() {
        return ended;
    }

    VirtualCopter model() {
        return sitl.map(SitlCopter::model).orElse(null);
    }

    void start(CountDownLatch ready, long[] release, RunRecorder recorder) {
        copter.start();
        flightThread = new Thread(() -> {
            try {
                fly(ready, release, recorder);
            } catch (RuntimeException e) {
                failure = "internal error: " + e;
                log.accept("UAV " + setup.id() + ": " + failure);
            } finally {
                ended = true;
            }
        }, "uav-" + setup.id() + "-flight");
        flightThread.setDaemon(true);
        flightThread.start();
    }

    private void fly(CountDownLatch ready, long[] release, RunRecorder recorder) {
        String who = "UAV " + setup.id() + ": ";
        FlightSteps steps = new FlightSteps(clock, line -> log.accept(who + line),
                stop::requested, stop::reason, stop::request);
        if (!steps.await(() -> copter.linkUp() && copter.home().isPresent()
                && copter.gpsFix() && copter.telemetry().isPresent(),
                ViaMavlinkSimulation.READY_TIMEOUT, () -> { })) {
            failure = stop.requested() ? "stopped" : "the copter was not ready (link "
                    + (copter.linkUp() ? "up" : "down: " + copter.lastLinkError()) + ")";
            return;
        }
        GeoPoint home = copter.home().orElseThrow();
        try {
            UploadReport r = steps.get(copter.uploadMission(MissionItems.forUpload(mission,
                    home)), 60);
            log.accept(String.format(Locale.ROOT, "%smission uploaded: %d items "
                    + "(home included) in %.1f s", who, r.items(), r.seconds()));
        } catch (ExecutionException | TimeoutException e) {
            failure = "mission upload failed: " + FlightSteps.reason(e);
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
        Optional<String> failed = steps.takeOff(copter, altitude, setup.speed());
        if (failed.isPresent()) {
            failure = failed.get();
            return;
        }
        flown = true;
        // The scenario's "end" is in the mission already: a mission that ends in the air holds.
        if (steps.flyUntilLanded(copter, mission, setup.flightPlan(), FlightEnd.HOLD)) {
            long end = clock.nanoTime();
            uav.finished(recorder.seconds(end));
            recorder.record(end, setup.id(), "finished");
            log.accept(who + "landed and disarmed");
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
