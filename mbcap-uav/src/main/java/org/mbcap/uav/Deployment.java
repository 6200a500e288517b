package org.mbcap.uav;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.PrintWriter;
import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.time.InstantSource;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.TreeMap;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Future;
import java.util.concurrent.TimeoutException;
import java.util.function.BooleanSupplier;
import org.mbcap.beacon.BeaconSecurity;
import org.mbcap.beacon.RejectReason;
import org.mbcap.control.ActionResult;
import org.mbcap.control.AgentSetup;
import org.mbcap.control.ControlAgent;
import org.mbcap.control.ControlEndpoint;
import org.mbcap.control.ControlSecurity;
import org.mbcap.control.ControlSocket;
import org.mbcap.control.ExperimentHooks;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.log.AtomicFiles;
import org.mbcap.mission.FlightPlan;
import org.mbcap.mission.FlightPlans;
import org.mbcap.mission.Mission;
import org.mbcap.net.Radio;
import org.mbcap.net.UdpBroadcastRadio;
import org.mbcap.protocol.MbcapParamsJson;
import org.mbcap.protocol.ProtocolEvent;
import org.mbcap.runtime.Clock;
import org.mbcap.runtime.GapHistogram;
import org.mbcap.runtime.HeardSenders;
import org.mbcap.runtime.Listener;
import org.mbcap.runtime.ThreadedRunner;
import org.mbcap.runtime.UavNode;
import org.mbcap.uav.mavlink.AutopilotClock;
import org.mbcap.uav.mavlink.CopterEvent;
import org.mbcap.uav.mavlink.CopterStats;
import org.mbcap.uav.mavlink.MavMissionItem;
import org.mbcap.uav.mavlink.MavlinkCopter;
import org.mbcap.uav.mavlink.MissionItems;
import org.mbcap.uav.mavlink.UploadReport;
import org.mbcap.uav.mavlink.gcs.Geo;
import org.mbcap.uav.mavlink.gcs.LiveFleet;

/**
 * One flight of a deployed UAV, start to finish: open the logs and the beacon socket, connect
 * to the flight controller and wait for its heartbeat, home and GPS fix, fix the UTM plane
 * from the home, run the pre-flight checks ({@link PreflightCheck}: on the ground, disarmed,
 * the mission near home), upload the mission (and check it by downloading it back), start the
 * protocol on its three threads, wait for the start, then wait for the autopilot to say it
 * can fly, GUIDED, arm, take off, AUTO, planned speed ({@link FlightSteps}, retried while a
 * starting autopilot refuses), and fly until the copter has landed and disarmed. A stop
 * (SIGINT, SIGTERM) ends the wait at any point; the logs are synced and closed either way. A
 * stop in flight leaves the flight controller flying its mission on its own.
 *
 * <p>Time is the flight controller's ({@link AutopilotClock}): against a SITL sped up with
 * {@code --speedup} every timeout and log time follows the SITL's clock.
 */
public final class Deployment {

    /** How many senders the last status line names; events.jsonl has every one. */
    private static final int STATUS_SENDERS = 8;

    private final DeploymentSettings settings;
    private final PrintWriter out;
    private final AutopilotClock clock = new AutopilotClock(Clock.system(), 1.0);
    private final Object stopLock = new Object();
    private volatile boolean stopRequested;
    private volatile String stopReason = "";
    private volatile DeploymentController controller;
    private volatile boolean finished;
    /** Whether the logs and the replay state are written; reports each failure once. */
    private final LogHealth health = new LogHealth(this::warn);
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
        // A folder that cannot be written is reported and retried: the flight goes on
        // without its logs rather than without its protocol (issue 23, attack 3).
        FlightRecorder recorder = FlightRecorder.open(settings.logDir(), settings.uavId(), t0,
                health);
        writeManifest();
        ReplayKeeper keeper = ReplayKeeper.start(stateDir(), settings.uavId(),
                InstantSource.system().instant().getEpochSecond(), health, this::warn);
        UdpBroadcastRadio radio = null;
        MavlinkCopter copter = null;
        ThreadedRunner runner = null;
        LiveFleet live = LiveFleet.NONE;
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
            copter.addAutopilotTimeListener(ms -> clock.onAutopilotTime("fc", ms));
            FlightRecorder rec = recorder;
            copter.addEventListener(rec::onCopterEvent);
            copter.addEventListener(this::report);
            copter.addTelemetryListener(rec::onTelemetry);
            try {
                live = LiveFleet.open(settings.live(), this::warn);
                live.addMavlink(settings.uavId(), copter, Geo.of(copter), true);
            } catch (IOException e) {
                status("cannot show the flight to --gcs or write --tlog: " + e.getMessage());
                outcome = "no ground-station port or telemetry log";
                code = ExitCodes.UNAVAILABLE;
                return code;
            }
            if (live.enabled()) {
                status("live: " + live.describe() + live.tlog(settings.uavId())
                        .map(f -> " (" + f.getFileName() + ")").orElse(""));
            }
            copter.start();
            controller = new DeploymentController(copter);
            flight = new Flight(copter, recorder, keeper, live);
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
            live.close();
            if (flight != null && flight.node != null) {
                recordBeacons(recorder, flight, radio);
            }
            keeper.close();
            record(recorder, stats, code, outcome);
            recorder.close();
            if (recorder.lostLines() > 0) {
                status("warning: " + recorder.lostLines() + " log lines were lost to write "
                        + "failures");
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
    private RemoteControl openRemoteControl(MavlinkCopter copter, UavNode node, FlightPlan plan,
            ReplayKeeper keeper) throws IOException {
        ControlSecurity security = settings.fleetKey().map(ControlSecurity::signed)
                .orElseGet(ControlSecurity::insecure);
        ControlSocket socket = ControlSocket.open(settings.beacons().broadcast(),
                settings.controlPort());
        ExperimentHooks hooks = new ExperimentHooks() {
            @Override
            public ActionResult setup() {
                return PreflightCheck.onTheGround(copter).map(ActionResult::refused)
                        .orElseGet(() -> ActionResult.done("ready"));
            }

            @Override
            public ActionResult start() {
                return controller.start() ? ActionResult.done("taking off")
                        : ActionResult.refused("the flight is stopping");
            }
        };
        ControlAgent agent = new ControlAgent(new AgentSetup(settings.uavId(), copter,
                Optional.of(node), plan, hooks, settings.autostart(), UavMain.version(),
                copter.projection()),
                security, socket, clock, InstantSource.system());
        // What it obeyed before a restart is a replay now (issue 23, attack 6).
        keeper.keep(agent);
        agent.reportLogFailures(health::failing);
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

    /**
     * How beacons are signed: with the fleet key's beacon key, in this start's epoch (above
     * the last start's: {@link ReplayKeeper}), and checked (required unless --insecure).
     */
    private BeaconSecurity beaconSecurity(int epoch) {
        return settings.fleetKey().map(k -> BeaconSecurity.signed(k.beaconKey(),
                settings.requireAuth(), epoch)).orElse(BeaconSecurity.NONE);
    }

    /** The folder of what a UAV remembers between flights: beside its flights' folders. */
    private Path stateDir() {
        Path parent = settings.logDir().toAbsolutePath().getParent();
        return parent != null ? parent : settings.logDir().toAbsolutePath();
    }

    /**
     * Writes what the beacon radio did: {@code beacon_stats} (sent, and the Listener's counts)
     * and one {@code beacons_from} per other sender heard, with a status line.
     */
    private void recordBeacons(FlightRecorder recorder, Flight flight, UdpBroadcastRadio radio) {
        long now = clock.nanoTime();
        Listener.Stats s = flight.node.listener().stats();
        List<Object> fields = new ArrayList<>(List.of("sent", radio.sentCount(),
                "datagrams", s.datagrams(), "stored", s.stored(), "own", s.own(), "outdated",
                s.outdated(), "rejected", s.rejectedTotal()));
        StringBuilder reasons = new StringBuilder();
        for (Map.Entry<RejectReason, Long> r : new TreeMap<>(s.rejected())
                .entrySet()) {
            if (r.getValue() > 0) {
                fields.add("rejected_" + r.getKey().name().toLowerCase(Locale.ROOT));
                fields.add(r.getValue());
                reasons.append(reasons.length() == 0 ? " (" : ", ").append(r.getValue())
                        .append(' ').append(r.getKey());
            }
        }
        GapHistogram sent = flight.sentGaps;
        fields.addAll(List.of("sent_gap_p50_ms", millis(sent.quantileNanos(0.5)),
                "sent_gap_p99_ms", millis(sent.quantileNanos(0.99)), "sent_gap_max_ms",
                millis(sent.maxNanos())));
        recorder.record(now, "beacon_stats", fields.toArray());
        // Only accepted beacons are counted by sender, and at most HeardSenders' bound of
        // them: a flood under fresh ids made this line 100 kB (issue 23, attack 8).
        StringBuilder from = new StringBuilder();
        int listed = 0;
        Map<Long, Long> heard = flight.heard.snapshot();
        for (Map.Entry<Long, Long> e : heard.entrySet()) {
            GapHistogram g = flight.heard.gaps(e.getKey()).orElseGet(GapHistogram::new);
            recorder.record(now, "beacons_from", "sender", e.getKey(), "datagrams",
                    e.getValue(), "gap_p50_ms", millis(g.quantileNanos(0.5)), "gap_p99_ms",
                    millis(g.quantileNanos(0.99)), "gap_max_ms", millis(g.maxNanos()));
            if (listed++ < STATUS_SENDERS) {
                from.append(from.length() == 0 ? "" : ", ").append(e.getValue())
                        .append(" from ").append(e.getKey());
            }
        }
        if (heard.size() > STATUS_SENDERS) {
            from.append(" and ").append(heard.size() - STATUS_SENDERS).append(" more senders");
        }
        if (flight.heard.others() > 0) {
            recorder.record(now, "beacons_from_others", "datagrams", flight.heard.others());
            from.append(" and ").append(flight.heard.others()).append(" from senders beyond "
                    + HeardSenders.DEFAULT_MAX_SENDERS);
        }
        status("beacons: " + radio.sentCount() + " sent (gaps p50 " + millis(sent.quantileNanos(
                0.5)) + " ms, p99 " + millis(sent.quantileNanos(0.99)) + " ms, max "
                + millis(sent.maxNanos()) + " ms); heard " + (from.length() == 0
                ? "nobody" : from) + "; " + s.stored() + " stored, " + s.rejectedTotal()
                + " rejected" + (reasons.length() == 0 ? "" : reasons + ")"));
    }

    private static long millis(long nanos) {
        return Math.round(nanos / 1e6);
    }

    private void record(FlightRecorder recorder, CopterStats stats, int code, String outcome) {
        long now = clock.nanoTime();
        if (stats != null) {
            double rate = clock.measuredRate().orElse(Double.NaN);
            if (Math.abs(rate - 1) > 0.1) {
                status(String.format(Locale.ROOT, "the flight controller's clock ran at %.2fx "
                        + "the wall (a SITL with --speedup?); the jar's times followed it",
                        rate));
            }
            recorder.record(now, "link_stats", "messages", stats.link().messagesReceived(),
                    "bytes", stats.link().bytesReceived(), "skipped_bytes",
                    stats.link().bytesSkipped(), "crc_errors", stats.link().crcErrors(),
                    "unknown_messages", stats.link().unknownMessages(), "heartbeats",
                    stats.heartbeats(), "link_losses", stats.linkLosses(), "mode_retries",
                    stats.modeRetries(), "command_resends", stats.commandResends(),
                    "bad_positions", stats.badPositions(), "reboots", stats.reboots(),
                    "fc_clock_rate", Double.isNaN(rate) ? "unknown" : rate);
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
        private final ReplayKeeper keeper;
        private UavNode node;
        private final HeardSenders heard = new HeardSenders(HeardSenders.DEFAULT_MAX_SENDERS);
        private final GapHistogram sentGaps = new GapHistogram();
        private RemoteControl remote = RemoteControl.NONE;
        private String outcome = "stopped";
        private final LiveFleet live;

        Flight(MavlinkCopter copter, FlightRecorder recorder, ReplayKeeper keeper,
                LiveFleet live) {
            this.copter = copter;
            this.recorder = recorder;
            this.keeper = keeper;
            this.live = live;
        }

        int fly(UdpBroadcastRadio radio) {
            status("UAV " + settings.uavId() + " (" + settings.idSource() + "): connecting to "
                    + "the flight controller on " + settings.fc().text() + "; beacons to "
                    + settings.beacons());
            double startup = settings.config().startupTimeout();
            Optional<String> notReady = steps.awaitConnected(copter, startup);
            if (notReady.isPresent()) {
                status(notReady.get());
                return stoppedOr(ExitCodes.UNAVAILABLE, notReady.get());
            }
            GeoPoint home = copter.home().orElseThrow();
            Mission mission = settings.mission();
            // Before anything is planned or sent: a mission from another continent cannot
            // even be projected into the home's UTM plane.
            Optional<String> refused = preflight(mission, home);
            if (refused.isPresent()) {
                return stoppedOr(ExitCodes.PREFLIGHT_REFUSED, refused.get());
            }
            Optional<String> unfit = MissionChecks.check(mission, home);
            if (unfit.isPresent()) {
                status("--mission " + settings.missionFile() + ": " + unfit.get());
                return stoppedOr(ExitCodes.BAD_INPUT, "mission refused: " + unfit.get());
            }
            UtmProjection projection = copter.projection().orElseThrow();
            FlightPlan plan;
            try {
                plan = FlightPlans.from(new Mission(Optional.of(home), mission.items(),
                        mission.plannedSpeed()), projection, home.altitude(),
                        settings.config().rtlAltitude(), settings.config().takeoffAltitude()
                                .map(OptionalDouble::of).orElse(OptionalDouble.empty()));
            } catch (IllegalArgumentException farOff) {
                String why = "the mission cannot be flown from this home (" + projection
                        + "): " + farOff.getMessage();
                status(why);
                return stoppedOr(ExitCodes.BAD_INPUT, why);
            }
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
            // Each send is timed: the period must hold under a flood (issue 23, item 1).
            Radio timed = (data, offset, length) -> {
                sentGaps.event(clock.nanoTime());
                radio.broadcast(data, offset, length);
            };
            node = new UavNode(settings.uavId(), settings.params(), copter, timed, plan,
                    speed, live.events(settings.uavId(), this::onProtocolEvent),
                    beaconSecurity(keeper.epoch()));
            // The ground stations are shown every UAV this one hears.
            live.watch(settings.uavId(), node, clock, () -> heard.snapshot().keySet());
            // What it heard before a restart is a replay now (issue 23, attack 4).
            node.listener().verifier().ifPresent(keeper::keep);
            node.listener().reportTo(this::onRejected, heard);
            runner = new ThreadedRunner(node, clock, radio);
            runner.start();
            try {
                remote = openRemoteControl(copter, node, plan, keeper);
            } catch (IOException e) {
                status("cannot open the control socket: " + e.getMessage());
                return stoppedOr(ExitCodes.UNAVAILABLE, "no control socket");
            }
            recorder.record(clock.nanoTime(), "remote_control", "via", remote.describe(),
                    "beacons", settings.fleetKey().isEmpty() ? "unsigned" : settings.requireAuth()
                            ? "signed, signatures required" : "signed, unsigned accepted",
                    "beacon_epoch", Integer.toUnsignedLong(keeper.epoch()));
            if (settings.fleetKey().isEmpty()) {
                status("INSECURE: anyone on the network can command this UAV (--insecure)");
            } else if (!settings.requireAuth()) {
                status("INSECURE: unsigned beacons are accepted, so anyone on the network can "
                        + "make this UAV stop or land (--insecure)");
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
            Optional<String> inTheAir = PreflightCheck.onTheGround(copter);
            if (inTheAir.isPresent()) {
                String why = "refused to take off: " + inTheAir.get();
                status(why);
                recorder.record(clock.nanoTime(), "preflight_refused", "reason", why);
                return stoppedOr(ExitCodes.PREFLIGHT_REFUSED, why);
            }
            recorder.record(clock.nanoTime(), "phase", "name", "takeoff");
            if (!takeOff(mission, plan, speed)) {
                return stoppedOr(ExitCodes.UNAVAILABLE, outcome);
            }
            recorder.record(clock.nanoTime(), "phase", "name", "mission");
            status("flying the mission in AUTO");
            return flyUntilLanded(mission, plan);
        }

        /**
         * The pre-flight checks, before anything touches the flight controller's mission: on
         * the ground and disarmed (never overridden), and the mission near home (--force).
         */
        private Optional<String> preflight(Mission mission, GeoPoint home) {
            Optional<String> why = PreflightCheck.onTheGround(copter);
            if (why.isEmpty()) {
                why = PreflightCheck.nearHome(mission, home, settings.config().maxHomeDistance());
                if (why.isPresent() && settings.force()) {
                    status("warning (--force): " + why.get());
                    recorder.record(clock.nanoTime(), "preflight_forced", "reason", why.get());
                    why = Optional.empty();
                }
            }
            why.ifPresent(w -> {
                status("refused to start: " + w);
                recorder.record(clock.nanoTime(), "preflight_refused", "reason", w);
            });
            return why.map(w -> "refused to start: " + w);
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
            double startup = settings.config().startupTimeout();
            Optional<String> failed = steps.awaitCanFly(copter, startup);
            if (failed.isEmpty()) {
                failed = steps.takeOff(copter, altitude, speed, startup);
            } else {
                status(failed.get());
            }
            failed.ifPresent(f -> outcome = f);
            return failed.isEmpty();
        }

        private int flyUntilLanded(Mission mission, FlightPlan plan) {
            FlightSteps.Outcome end = steps.flyUntilLanded(copter, mission, plan,
                    settings.config().end());
            if (end.end() == FlightSteps.End.STOPPED) {
                status("stopped in flight: the flight controller goes on with its mission");
                return stoppedOr(ExitCodes.OK, "stopped in flight");
            }
            outcome = end.reason();
            status(outcome);
            if (end.end() == FlightSteps.End.FAILED) {
                recorder.record(clock.nanoTime(), "flight_failed", "reason", outcome);
                return ExitCodes.FLIGHT_FAILED;
            }
            return ExitCodes.OK;
        }

        /** A refused beacon, at most once every 10 s per reason (Listener). */
        private void onRejected(long now, RejectReason reason, long total, long since,
                String detail) {
            recorder.record(now, "beacon_rejected", "reason", reason.name(), "count", since,
                    "total", total, "detail", detail);
            status("beacons refused: " + since + " " + reason + " since the last report ("
                    + total + " in all), latest " + detail);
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
        } else if (e instanceof CopterEvent.Rebooted r) {
            status(String.format(Locale.ROOT, "the flight controller REBOOTED (its clock went "
                    + "from %.1f s back to %.1f s)", r.fromMillis() / 1e3, r.toMillis() / 1e3));
        } else if (e instanceof CopterEvent.SpeedNotApplied n) {
            status(String.format(Locale.ROOT, "the flight controller refused the planned "
                    + "speed %.1f m/s after AUTO started (%s)", n.speed(), n.result()));
        }
    }

    private void status(String line) {
        synchronized (out) {
            out.println("mbcap-uav: " + line);
            out.flush();
        }
    }

    /** A warning: a status line, and the same on stderr for whoever watches only that. */
    private void warn(String line) {
        status(line);
        System.err.println("mbcap-uav: " + line);
        System.err.flush();
    }

    private void writeManifest() {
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
        root.put("startupTimeout", settings.config().startupTimeout());
        root.put("force", settings.force());
        root.set("protocol", MbcapParamsJson.toTree(settings.params()));
        root.putPOJO("commandLine", settings.commandLine());
        Path file = settings.logDir().resolve("run.json");
        try {
            Files.createDirectories(settings.logDir());
            AtomicFiles.writeString(file, json.writeValueAsString(root)
                    + System.lineSeparator(), false);
        } catch (IOException e) {
            health.failed(file.toString(), LogFile.describe(e));
        }
    }
}
