package org.mbcap.uav;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.PrintWriter;
import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.time.Instant;
import java.time.InstantSource;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Future;
import java.util.concurrent.TimeoutException;
import java.util.function.BooleanSupplier;
import org.mbcap.beacon.BeaconSecurity;
import org.mbcap.control.ActionResult;
import org.mbcap.control.AgentSetup;
import org.mbcap.control.ControlAgent;
import org.mbcap.control.ControlEndpoint;
import org.mbcap.control.ControlSecurity;
import org.mbcap.control.ControlSocket;
import org.mbcap.control.Experiment;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.mission.FlightPlan;
import org.mbcap.mission.FlightPlans;
import org.mbcap.mission.Mission;
import org.mbcap.net.UdpBroadcastRadio;
import org.mbcap.protocol.MbcapParamsJson;
import org.mbcap.protocol.ProtocolEvent;
import org.mbcap.runtime.Clock;
import org.mbcap.runtime.Listener;
import org.mbcap.runtime.ThreadedRunner;
import org.mbcap.runtime.UavNode;
import org.mbcap.uav.mavlink.CopterEvent;
import org.mbcap.uav.mavlink.CopterStats;
import org.mbcap.uav.mavlink.MavMissionItem;
import org.mbcap.uav.mavlink.MavlinkCopter;
import org.mbcap.uav.mavlink.MissionItems;
import org.mbcap.uav.mavlink.UploadReport;

/**
 * One flight of a deployed UAV, start to finish: open the logs and the beacon socket, connect
 * to the flight controller and wait for its heartbeat, home and GPS fix, fix the UTM plane
 * from the home, upload the mission (and check it by downloading it back), start the protocol
 * on its three threads, wait for the start, then GUIDED, arm, take off, AUTO, and fly until
 * the copter has landed and disarmed. A stop (SIGINT, SIGTERM) ends the wait at any point;
 * the logs are synced and closed either way. A stop in flight leaves the flight controller
 * flying its mission on its own.
 */
public final class Deployment {

    private final DeploymentSettings settings;
    private final PrintWriter out;
    private final Clock clock = Clock.system();
    private final Object stopLock = new Object();
    private volatile boolean stopRequested;
    private volatile String stopReason = "";
    private volatile DeploymentController controller;
    private volatile boolean finished;
    private final FlightSteps steps = new FlightSteps(clock, this::status,
            () -> stopRequested, () -> stopReason, this::requestStop);

    /** Prepares the flight; {@code out} gets one status line per step. */
    public Deployment(DeploymentSettings settings, PrintWriter out) {
        this.settings = settings;
        this.out = out;
    }

    /** Asks the flight to stop (from a signal handler); {@link #run()} then returns. */
    public void requestStop(String reason) {
        synchronized (stopLock) {
            stopReason = reason;
            stopRequested = true;
        }
    }

    /** Tells whether {@link #run()} has finished, logs closed. */
    public boolean finished() {
        return finished;
    }

    /** Returns the controller once the copter is connected, for a remote start. */
    public Optional<DeploymentController> controller() {
        return Optional.ofNullable(controller);
    }

    /** Flies; returns the exit code ({@link ExitCodes}). */
    public int run() {
        long t0 = clock.nanoTime();
        FlightRecorder recorder;
        try {
            recorder = FlightRecorder.open(settings.logDir(), settings.uavId(), t0);
            writeManifest();
        } catch (IOException e) {
            status("cannot write the logs to " + settings.logDir() + ": " + e.getMessage());
            finished = true;
            return ExitCodes.UNAVAILABLE;
        }
        UdpBroadcastRadio radio = null;
        MavlinkCopter copter = null;
        ThreadedRunner runner = null;
        RemoteControl remote = RemoteControl.NONE;
        Flight flight = null;
        int code = ExitCodes.INTERNAL;
        String outcome = "internal error";
        try {
            BeaconTarget b = settings.beacons();
            try {
                radio = UdpBroadcastRadio.open(new InetSocketAddress(b.port()),
                        new InetSocketAddress(b.broadcast(), b.port()));
            } catch (IOException e) {
                status("cannot open the beacon socket: " + e.getMessage());
                outcome = "no beacon socket";
                code = ExitCodes.UNAVAILABLE;
                return code;
            }
            recorder.record(t0, "start", "fc", settings.fc().text(), "mission",
                    settings.missionFile().toString(), "beacons", b.toString(), "id_source",
                    settings.idSource());
            copter = new MavlinkCopter(settings.fc(), settings.config().copter(), clock);
            FlightRecorder rec = recorder;
            copter.addEventListener(rec::onCopterEvent);
            copter.addEventListener(this::report);
            copter.addTelemetryListener(rec::onTelemetry);
            copter.start();
            controller = new DeploymentController(copter);
            flight = new Flight(copter, recorder);
            try {
                code = flight.fly(radio);
            } finally {
                remote = flight.remote;
            }
            runner = flight.runner;
            outcome = flight.outcome;
            return code;
        } catch (RuntimeException e) {
            status("internal error: " + e);
            e.printStackTrace(new PrintWriter(out, true));
            code = ExitCodes.INTERNAL;
            return code;
        } finally {
            remote.close();
            if (runner != null) {
                runner.close();
            }
            if (radio != null) {
                radio.close();
            }
            CopterStats stats = copter == null ? null : copter.stats();
            if (copter != null) {
                copter.close();
            }
            if (flight != null && flight.node != null) {
                recordBeacons(recorder, flight, radio);
            }
            record(recorder, stats, code, outcome);
            try {
                recorder.close();
            } catch (IOException e) {
                status("cannot close the logs: " + e.getMessage());
            }
            finished = true;
        }
    }

    /**
     * The one place the remote control channel is plugged in: the companion's ControlAgent
     * (core {@code control/}, docs/protocol.md) on the beacons' broadcast network, answering
     * for {@code node}; {@code start} releases the deployment's own take-off sequence. It is
     * closed with the flight.
     */
    private RemoteControl openRemoteControl(MavlinkCopter copter, UavNode node, FlightPlan plan)
            throws IOException {
        ControlSecurity security = settings.fleetKey().map(ControlSecurity::signed)
                .orElseGet(ControlSecurity::insecure);
        ControlSocket socket = ControlSocket.open(settings.beacons().broadcast(),
                settings.controlPort());
        Experiment experiment = new Experiment() {
            @Override
            public ActionResult setup() {
                if (copter.telemetry().isEmpty()) {
                    return ActionResult.refused("no telemetry from the flight controller");
                }
                return copter.telemetry().get().armed()
                        ? ActionResult.refused("armed already: land and disarm first")
                        : ActionResult.done("ready");
            }

            @Override
            public ActionResult start() {
                return controller.start() ? ActionResult.done("taking off")
                        : ActionResult.refused("the flight is stopping");
            }
        };
        ControlAgent agent = new ControlAgent(new AgentSetup(settings.uavId(), copter,
                Optional.of(node), plan, experiment, settings.autostart(), UavMain.version(),
                copter.projection()),
                security, socket, clock, InstantSource.system());
        ControlEndpoint endpoint = ControlEndpoint.start(socket, List.of(agent), clock);
        String via = "control protocol on UDP " + settings.controlPort() + ", "
                + security.describe();
        return new RemoteControl() {
            @Override
            public String describe() {
                return via;
            }

            @Override
            public void close() {
                endpoint.close();
                socket.close();
            }
        };
    }

    /** How beacons are signed: with the fleet key's beacon key, counting from now in µs. */
    private BeaconSecurity beaconSecurity() {
        return settings.fleetKey().map(k -> BeaconSecurity.signed(k.beaconKey(),
                settings.requireAuth(), System.currentTimeMillis() * 1000))
                .orElse(BeaconSecurity.NONE);
    }

    /**
     * Writes what the beacon radio did: {@code beacon_stats} (sent, and the Listener's counts)
     * and one {@code beacons_from} per other sender heard, with a status line.
     */
    private void recordBeacons(FlightRecorder recorder, Flight flight, UdpBroadcastRadio radio) {
        long now = clock.nanoTime();
        Listener.Stats s = flight.node.listener().stats();
        recorder.record(now, "beacon_stats", "sent", radio.sentCount(), "datagrams",
                s.datagrams(), "stored", s.stored(), "own", s.own(), "outdated", s.outdated(),
                "rejected", s.rejectedTotal());
        StringBuilder from = new StringBuilder();
        for (Map.Entry<Long, Long> e : flight.heard.snapshot().entrySet()) {
            recorder.record(now, "beacons_from", "sender", e.getKey(), "datagrams",
                    e.getValue());
            from.append(from.length() == 0 ? "" : ", ").append(e.getValue()).append(" from ")
                    .append(e.getKey());
        }
        status("beacons: " + radio.sentCount() + " sent; heard " + (from.length() == 0
                ? "nobody" : from) + "; " + s.stored() + " stored, " + s.rejectedTotal()
                + " rejected");
    }

    private void record(FlightRecorder recorder, CopterStats stats, int code, String outcome) {
        long now = clock.nanoTime();
        if (stats != null) {
            recorder.record(now, "link_stats", "messages", stats.link().messagesReceived(),
                    "bytes", stats.link().bytesReceived(), "skipped_bytes",
                    stats.link().bytesSkipped(), "crc_errors", stats.link().crcErrors(),
                    "unknown_messages", stats.link().unknownMessages(), "heartbeats",
                    stats.heartbeats(), "link_losses", stats.linkLosses(), "mode_retries",
                    stats.modeRetries(), "command_resends", stats.commandResends(),
                    "bad_positions", stats.badPositions());
        }
        recorder.record(now, "shutdown", "exit_code", code, "outcome", outcome, "stop_reason",
                stopReason);
        // On a signal the JVM exits with 128 + the signal number, whatever run() returns.
        status("stopped: " + outcome + (code == ExitCodes.INTERRUPTED
                ? " (exit 130 on SIGINT, 143 on SIGTERM)" : " (exit " + code + ")"));
    }

    /** The steps of one flight, with what they open. */
    private final class Flight {
        private final MavlinkCopter copter;
        private final FlightRecorder recorder;
        private ThreadedRunner runner;
        private UavNode node;
        private SenderCounts heard;
        private RemoteControl remote = RemoteControl.NONE;
        private String outcome = "stopped";

        Flight(MavlinkCopter copter, FlightRecorder recorder) {
            this.copter = copter;
            this.recorder = recorder;
        }

        int fly(UdpBroadcastRadio radio) {
            status("UAV " + settings.uavId() + " (" + settings.idSource() + "): connecting to "
                    + "the flight controller on " + settings.fc().text() + "; beacons to "
                    + settings.beacons());
            if (!awaitReady()) {
                return stoppedOr(ExitCodes.UNAVAILABLE, "flight controller not ready");
            }
            GeoPoint home = copter.home().orElseThrow();
            UtmProjection projection = copter.projection().orElseThrow();
            Mission mission = settings.mission();
            FlightPlan plan = FlightPlans.from(new Mission(Optional.of(home), mission.items(),
                    mission.plannedSpeed()), projection, home.altitude(),
                    settings.config().rtlAltitude(), settings.config().takeoffAltitude()
                            .map(OptionalDouble::of).orElse(OptionalDouble.empty()));
            double speed = mission.plannedSpeed().orElse(settings.config().plannedSpeed());
            recorder.record(clock.nanoTime(), "ready", "home_lat", home.latitudeDeg(),
                    "home_lon", home.longitudeDeg(), "home_alt", home.altitude(), "utm",
                    projection.toString());
            status(String.format(Locale.ROOT, "home %.6f, %.6f, %.1f m; %s (the"
                    + " companion's beacons --zone %d%s)", home.latitudeDeg(),
                    home.longitudeDeg(), home.altitude(), projection, projection.zone(),
                    projection.north() ? "N" : "S"));
            if (!upload(MissionItems.forUpload(mission, home))) {
                return stoppedOr(ExitCodes.UNAVAILABLE, outcome);
            }
            node = new UavNode(settings.uavId(), settings.params(), copter, radio, plan,
                    speed, this::onProtocolEvent, beaconSecurity());
            heard = new SenderCounts(radio, settings.uavId());
            runner = new ThreadedRunner(node, clock, heard);
            runner.start();
            try {
                remote = openRemoteControl(copter, node, plan);
            } catch (IOException e) {
                status("cannot open the control socket: " + e.getMessage());
                return stoppedOr(ExitCodes.UNAVAILABLE, "no control socket");
            }
            recorder.record(clock.nanoTime(), "remote_control", "via", remote.describe(),
                    "beacons", settings.fleetKey().isEmpty() ? "unsigned" : settings.requireAuth()
                            ? "signed, signatures required" : "signed");
            if (settings.fleetKey().isEmpty()) {
                status("INSECURE: anyone on the network can command this UAV (--insecure)");
            }
            status("protocol " + settings.params().name() + " running on "
                    + String.join(", ", runner.threadNames()));
            if (settings.autostart()) {
                controller.start();
            } else {
                status("ready: waiting for the start command (--autostart takes off at once)");
            }
            if (!await(controller::started, 0, () -> { })) {
                return stoppedOr(ExitCodes.OK, "stopped before take-off");
            }
            recorder.record(clock.nanoTime(), "phase", "name", "takeoff");
            if (!takeOff(mission, plan, speed)) {
                return stoppedOr(ExitCodes.UNAVAILABLE, outcome);
            }
            recorder.record(clock.nanoTime(), "phase", "name", "mission");
            status("flying the mission in AUTO");
            return flyUntilLanded(mission, plan);
        }

        private boolean awaitReady() {
            double timeout = settings.config().startupTimeout();
            return await(() -> copter.linkUp() && copter.home().isPresent() && copter.gpsFix()
                    && copter.telemetry().isPresent(), timeout, () -> status(
                    "waiting for the flight controller: " + missing()));
        }

        private String missing() {
            if (!copter.linkUp()) {
                String err = copter.lastLinkError();
                return "no heartbeat yet" + (err.isEmpty() ? "" : " (" + err + ")");
            }
            if (copter.home().isEmpty()) {
                return "no home position yet";
            }
            if (!copter.gpsFix()) {
                return "no 3-D GPS fix yet";
            }
            return "no position yet";
        }

        private boolean upload(List<MavMissionItem> items) {
            UploadReport report;
            try {
                report = get(copter.uploadMission(items), 60);
            } catch (ExecutionException | TimeoutException e) {
                outcome = reason(e);
                status(outcome);
                return false;
            }
            recorder.record(clock.nanoTime(), "mission_uploaded", "items", report.items(),
                    "mission_requests", report.plainRequests(), "mission_request_ints",
                    report.intRequests(), "count_sends", report.countSends(), "seconds",
                    report.seconds());
            status(String.format(Locale.ROOT, "mission uploaded: %d items (home included) in "
                    + "%.1f s", report.items(), report.seconds()));
            try {
                List<MavMissionItem> back = get(copter.downloadMission(), 60);
                Optional<String> diff = MissionItems.difference(items, back);
                recorder.record(clock.nanoTime(), "mission_verified", "same", diff.isEmpty(),
                        "difference", diff.orElse(""));
                diff.ifPresent(d -> status("warning: the downloaded mission differs: " + d));
            } catch (ExecutionException | TimeoutException e) {
                status("warning: cannot download the mission back: " + reason(e));
            }
            return !stopRequested;
        }

        private boolean takeOff(Mission mission, FlightPlan plan, double speed) {
            double altitude = FlightSteps.takeoffAltitude(mission, plan,
                    settings.config().takeoffAltitude());
            Optional<String> failed = steps.takeOff(copter, altitude, speed);
            failed.ifPresent(f -> outcome = f);
            return failed.isEmpty();
        }

        private int flyUntilLanded(Mission mission, FlightPlan plan) {
            if (!steps.flyUntilLanded(copter, mission, plan, settings.config().end())) {
                status("stopped in flight: the flight controller goes on with its mission");
                return stoppedOr(ExitCodes.OK, "stopped in flight");
            }
            outcome = "landed and disarmed";
            status(outcome);
            return ExitCodes.OK;
        }

        private void onProtocolEvent(ProtocolEvent e) {
            recorder.onEvent(e);
            if (e instanceof ProtocolEvent.StateChanged s) {
                status("protocol: " + s.from() + " -> " + s.to() + " (" + s.reason() + ")");
            }
        }

        private int stoppedOr(int code, String why) {
            if (stopRequested) {
                outcome = "stopped by " + stopReason;
                return ExitCodes.INTERRUPTED;
            }
            outcome = why;
            return code;
        }
    }

    private boolean await(BooleanSupplier condition, double timeoutSeconds, Runnable progress) {
        return steps.await(condition, timeoutSeconds, progress);
    }

    private <T> T get(Future<T> f, long timeoutSeconds) throws ExecutionException,
            TimeoutException {
        return steps.get(f, timeoutSeconds);
    }

    private static String reason(Exception e) {
        return FlightSteps.reason(e);
    }

    private void report(CopterEvent e) {
        if (e instanceof CopterEvent.LinkChanged l) {
            status((l.up() ? "flight controller link up: " : "flight controller link LOST: ")
                    + l.reason());
        } else if (e instanceof CopterEvent.StatusText s) {
            status("flight controller: " + s.text());
        } else if (e instanceof CopterEvent.ModeChanged m) {
            status("mode " + m.from() + " -> " + m.to());
        }
    }

    private void status(String line) {
        synchronized (out) {
            out.println("mbcap-uav: " + line);
            out.flush();
        }
    }

    private void writeManifest() throws IOException {
        ObjectMapper json = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
        ObjectNode root = json.createObjectNode();
        root.put("tool", "mbcap-uav");
        root.put("version", UavMain.version());
        root.put("startedAt", Instant.now().toString());
        root.put("uav", settings.uavId());
        root.put("idSource", settings.idSource());
        root.put("fc", settings.fc().text());
        root.put("mission", settings.missionFile().toString());
        root.put("beacons", settings.beacons().toString());
        root.put("autostart", settings.autostart());
        root.set("protocol", MbcapParamsJson.toTree(settings.params()));
        root.putPOJO("commandLine", settings.commandLine());
        Files.writeString(settings.logDir().resolve("run.json"),
                json.writeValueAsString(root) + System.lineSeparator());
    }
}
