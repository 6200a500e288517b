package org.mbcap.uav.mavlink;

import io.dronefleet.mavlink.ardupilotmega.EkfStatusReport;
import io.dronefleet.mavlink.common.CommandAck;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.GpsRawInt;
import io.dronefleet.mavlink.common.HomePosition;
import io.dronefleet.mavlink.common.MavFrame;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionCurrent;
import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.common.MissionItemReached;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.MissionRequestInt;
import io.dronefleet.mavlink.common.RequestDataStream;
import io.dronefleet.mavlink.common.SetPositionTargetGlobalInt;
import io.dronefleet.mavlink.common.Statustext;
import io.dronefleet.mavlink.common.SysStatus;
import io.dronefleet.mavlink.common.SystemTime;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import io.dronefleet.mavlink.minimal.MavState;
import io.dronefleet.mavlink.minimal.MavType;
import io.dronefleet.mavlink.util.EnumValue;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import java.util.function.LongConsumer;
import org.mbcap.copter.Copter;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.runtime.Clock;

/**
 * A real (or SITL) ArduCopter behind a MAVLink link, as the protocol's {@link Copter}.
 *
 * <p>What it does, after mavlink-notes §2 and recommendation 2:
 * <ul>
 * <li>sends a 1 Hz GCS heartbeat, and takes the first autopilot heartbeat it hears (or the
 *     configured system id) as the flight controller;</li>
 * <li>asks for its telemetry, which ArduCopter does not send unasked (§2.3): SET_MESSAGE_INTERVAL
 *     for GLOBAL_POSITION_INT, GPS_RAW_INT, SYS_STATUS, MISSION_CURRENT, HOME_POSITION,
 *     SYSTEM_TIME and EKF_STATUS_REPORT (4.x), and REQUEST_DATA_STREAM for the POSITION,
 *     EXTENDED_STATUS and EXTRA3 groups (3.5.7 ignores SET_MESSAGE_INTERVAL;
 *     arducopter-measured.md §7), again when the position stops coming or the link returns;
 *     GET_HOME_POSITION and REQUEST_MESSAGE until the home is known (3.5.7 answers the first
 *     FAILED until it has one, 4.7 only the second);</li>
 * <li>keeps what says whether the autopilot can fly: the EKF_STATUS_REPORT flags and the last
 *     "PreArm:" or "Arm:" STATUSTEXT; and its clock (SYSTEM_TIME time_boot_ms), for listeners
 *     such as {@link AutopilotClock}; a clock that starts again is a reboot
 *     ({@link CopterEvent.Rebooted});</li>
 * <li>turns GLOBAL_POSITION_INT into {@link Telemetry} in the UTM plane fixed from the home
 *     (or configured), with the altitude above home as z;</li>
 * <li>changes modes until the heartbeat confirms them ({@link ModeChanger}), retries commands
 *     until their COMMAND_ACK ({@link PendingCommands}), uploads and downloads missions
 *     ({@link MissionUpload}, {@link MissionDownload}), and tracks MISSION_CURRENT and
 *     MISSION_ITEM_REACHED;</li>
 * <li>declares the link lost after {@code heartbeatTimeout} without a heartbeat once it is
 *     steady (five heartbeats in a row, none more than 2 s after the one before), and after
 *     {@code bootHeartbeatTimeout} before: a booting ArduCopter 3.5.7 is silent for 3.2 s.
 *     Then it reports a {@link CopterEvent.LinkChanged}, {@link #linkUp()} turns false so the
 *     protocol stops commanding, every command is refused, and a silent TCP link is reopened;
 *     the link is up again with the next heartbeat;</li>
 * <li>keeps the planned speed: after every switch into AUTO it sends DO_CHANGE_SPEED again
 *     (ArduCopter 4.x resets the speed to WPNAV_SPEED when AUTO starts and refuses the command
 *     outside AUTO, GUIDED and RTL), retried on a refusal.</li>
 * </ul>
 *
 * <p>Commands never block: they return whether the message was queued for the flight
 * controller, and their effect shows in later telemetry. Thread-safe: messages arrive on the
 * link's reader thread, a control thread ticks every 100 ms, and commands come from any thread;
 * all state sits behind one lock, and listeners are called after it is released.
 */
public final class MavlinkCopter implements Copter, AutoCloseable {

    private static final System.Logger LOG = System.getLogger(MavlinkCopter.class.getName());
    private static final long SECOND = 1_000_000_000L;
    private static final long TICK_MILLIS = 100;
    private static final int SAFETY_ARMED = 128;
    private static final int NO_HEADING = 65535;
    /** ArduCopter's type mask for "position only" (mavlink-notes §1.3, §2.5). */
    private static final int POSITION_ONLY = 3576;
    private static final int GUIDED_TARGET_SENDS = 3;
    /** Heartbeats in a row, each within {@link #STEADY_GAP} of the last, for a steady link. */
    static final int STEADY_HEARTBEATS = 5;
    private static final long STEADY_GAP = 2 * SECOND;
    private static final int SPEED_TRIES = 3;
    /** EKF_STATUS_REPORT flags: EKF_POS_HORIZ_ABS and EKF_CONST_POS_MODE. */
    private static final int EKF_POS_HORIZ_ABS = 16;
    private static final int EKF_CONST_POS_MODE = 128;

    private static final int CMD_TAKEOFF = 22;
    private static final int CMD_CHANGE_SPEED = 178;
    private static final int CMD_MISSION_START = 300;
    private static final int CMD_ARM_DISARM = 400;
    private static final int CMD_GET_HOME_POSITION = 410;
    private static final int CMD_SET_MESSAGE_INTERVAL = 511;
    private static final int CMD_REQUEST_MESSAGE = 512;

    private static final int MSG_SYS_STATUS = 1;
    private static final int MSG_SYSTEM_TIME = 2;
    private static final int MSG_EKF_STATUS_REPORT = 193;
    private static final int MSG_GPS_RAW_INT = 24;
    private static final int MSG_GLOBAL_POSITION_INT = 33;
    private static final int MSG_MISSION_CURRENT = 42;
    private static final int MSG_HOME_POSITION = 242;
    private static final int STREAM_EXTENDED_STATUS = 2;
    private static final int STREAM_POSITION = 6;
    private static final int STREAM_EXTRA3 = 12;

    private final MavlinkCopterConfig config;
    private final Clock clock;
    private final MavlinkLink link;
    private final long heartbeatTimeout;
    private final long bootHeartbeatTimeout;
    private final long reopenAfter;
    private final long positionPeriod;
    private final List<Consumer<Telemetry>> telemetryListeners = new CopyOnWriteArrayList<>();
    private final List<Consumer<CopterEvent>> eventListeners = new CopyOnWriteArrayList<>();
    private final List<LongConsumer> timeListeners = new CopyOnWriteArrayList<>();
    private final Object lock = new Object();
    private final PendingCommands commands;
    private final ModeChanger modes;
    private ScheduledExecutorService ticker;

    // Everything below is guarded by lock.
    private VehicleId vehicle;
    private boolean linkUp;
    private long lastHeartbeat;
    private long silentSince;
    private long lastGcsHeartbeat = Long.MIN_VALUE / 2;
    private FlightMode mode = FlightMode.UNKNOWN;
    private boolean armed;
    private GeoPoint home;
    private UtmProjection projection;
    private int gpsFixType;
    private OptionalDouble battery = OptionalDouble.empty();
    private int lastReachedSeq;
    private int missionCurrent = -1;
    private GeoPoint guidedTarget;
    private int guidedSends;
    private double heading;
    private long lastPosition = Long.MIN_VALUE / 2;
    private long lastGpsRaw = Long.MIN_VALUE / 2;
    private long streamsRequestedAt = Long.MIN_VALUE / 2;
    private long homeRequestedAt = Long.MIN_VALUE / 2;
    private MissionTransfer transfer;
    private Telemetry telemetry;
    private long heartbeats;
    private long linkLosses;
    private long reopens;
    private long streamRequests;
    private long badPositions;
    private int steadyHeartbeats;
    private boolean steady;
    private int ekfFlags = -1;
    private String lastArmingText = "";
    private long lastBootMillis = Long.MIN_VALUE;
    private long reboots;
    private double plannedSpeed = Double.NaN;
    private int speedTries;
    private long speedDueAt = Long.MAX_VALUE;
    private CompletableFuture<CommandResult> speedSent;
    private CommandResult speedOutcome;

    /** Prepares the copter on {@code spec}; {@link #start()} opens the link. */
    public MavlinkCopter(LinkSpec spec, MavlinkCopterConfig config, Clock clock) {
        this.config = config;
        this.clock = clock;
        this.heartbeatTimeout = Math.round(config.heartbeatTimeout() * SECOND);
        this.bootHeartbeatTimeout = Math.round(config.bootHeartbeatTimeout() * SECOND);
        this.reopenAfter = Math.round(config.reopenAfter() * SECOND);
        this.positionPeriod = Math.round(SECOND / config.positionRate());
        this.projection = config.projection().orElse(null);
        this.link = new MavlinkLink(spec, config.gcsSystemId(), config.gcsComponentId(),
                new LinkHandler());
        this.commands = new PendingCommands(link::send, SECOND, 3);
        this.modes = new ModeChanger(link::send, SECOND, 5);
        this.silentSince = clock.nanoTime();
    }

    /** Opens the link and starts the control thread (heartbeat, timeouts, retries). */
    public synchronized void start() {
        if (ticker != null) {
            throw new IllegalStateException("already started");
        }
        ticker = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "mavlink-control");
            t.setDaemon(true);
            return t;
        });
        link.start();
        ticker.scheduleAtFixedRate(this::tickSafely, 0, TICK_MILLIS, TimeUnit.MILLISECONDS);
    }

    /**
     * Shows {@code tap} every frame on the link, both ways, whole: a telemetry log, a ground
     * station (issue 22).
     */
    public void addFrameTap(MavlinkLink.FrameTap tap) {
        link.addFrameTap(tap);
    }

    /**
     * Sends {@code payload} (an io.dronefleet message) to the flight controller as this link's
     * own; false while the link is down. For requests a ground station relays, not commands.
     */
    public boolean sendToVehicle(Object payload) {
        return link.send(payload);
    }

    /** Registers {@code listener} for link, mode, command, mission and status-text events. */
    public void addEventListener(Consumer<CopterEvent> listener) {
        eventListeners.add(listener);
    }

    /**
     * Registers {@code listener} for the flight controller's clock: told its SYSTEM_TIME
     * time_boot_ms [ms] as each arrives, on the link's thread.
     */
    public void addAutopilotTimeListener(LongConsumer listener) {
        timeListeners.add(listener);
    }

    @Override
    public void addTelemetryListener(Consumer<Telemetry> listener) {
        telemetryListeners.add(listener);
    }

    @Override
    public Optional<Telemetry> telemetry() {
        synchronized (lock) {
            return Optional.ofNullable(telemetry);
        }
    }

    @Override
    public boolean linkUp() {
        synchronized (lock) {
            return linkUp;
        }
    }

    /** Returns the flight controller's home, once HOME_POSITION has arrived. */
    public Optional<GeoPoint> home() {
        synchronized (lock) {
            return Optional.ofNullable(home);
        }
    }

    /** Returns the UTM plane telemetry is given in, once fixed (configured, or from home). */
    public Optional<UtmProjection> projection() {
        synchronized (lock) {
            return Optional.ofNullable(projection);
        }
    }

    /** Tells whether GPS_RAW_INT reports at least a 3-D fix. */
    public boolean gpsFix() {
        synchronized (lock) {
            return gpsFixType >= 3;
        }
    }

    /**
     * Tells whether the link is steady: five heartbeats in a row, none more than 2 s after the
     * one before, since it came up. Until then a silence counts as a loss only after {@code
     * bootHeartbeatTimeout}.
     */
    public boolean linkSteady() {
        synchronized (lock) {
            return linkUp && steady;
        }
    }

    /** Returns the flags of the last EKF_STATUS_REPORT, empty if none has come. */
    public Optional<Integer> ekfFlags() {
        synchronized (lock) {
            return ekfFlags < 0 ? Optional.empty() : Optional.of(ekfFlags);
        }
    }

    /**
     * Tells whether the last EKF_STATUS_REPORT says the autopilot can navigate: an absolute
     * horizontal position (EKF_POS_HORIZ_ABS) and not the constant-position mode it holds
     * while waiting for GPS (ArduCopter's {@code ekf_position_ok()} once armed).
     */
    public boolean ekfPositionOk() {
        synchronized (lock) {
            return ekfFlags >= 0 && (ekfFlags & EKF_POS_HORIZ_ABS) != 0
                    && (ekfFlags & EKF_CONST_POS_MODE) == 0;
        }
    }

    /** Returns the last "PreArm: ..." or "Arm: ..." STATUSTEXT, or "" if none came. */
    public String lastArmingText() {
        synchronized (lock) {
            return lastArmingText;
        }
    }

    /**
     * Returns how the planned speed went since the copter last entered AUTO: ACCEPTED, the
     * last refusal after every try, or empty while it is still being sent (or nothing was
     * planned).
     */
    public Optional<CommandResult> speedOutcome() {
        synchronized (lock) {
            return Optional.ofNullable(speedOutcome);
        }
    }

    /** Returns the planned speed set with {@link #setSpeed}, or NaN. */
    public double plannedSpeed() {
        synchronized (lock) {
            return plannedSpeed;
        }
    }

    /** Returns the flight mode of the last heartbeat. */
    public FlightMode mode() {
        synchronized (lock) {
            return mode;
        }
    }

    /** Tells whether the last heartbeat said armed. */
    public boolean armed() {
        synchronized (lock) {
            return armed;
        }
    }

    /** Returns the flight controller's system id, once its heartbeat was heard. */
    public Optional<Integer> vehicleSystemId() {
        synchronized (lock) {
            return vehicle == null ? Optional.empty() : Optional.of(vehicle.systemId());
        }
    }

    /** Returns the last MISSION_CURRENT seq, or -1 before any. */
    public int missionCurrent() {
        synchronized (lock) {
            return missionCurrent;
        }
    }

    /** Returns the last MISSION_ITEM_REACHED seq, 0 before any (since the last upload). */
    public int lastReachedSeq() {
        synchronized (lock) {
            return lastReachedSeq;
        }
    }

    /** Returns the counters. */
    public CopterStats stats() {
        synchronized (lock) {
            return new CopterStats(link.stats(), heartbeats, linkLosses, reopens,
                    modes.retries(), commands.resends(), streamRequests, badPositions, reboots);
        }
    }

    /** Returns why the link last closed or failed to open, or "". */
    public String lastLinkError() {
        return link.lastError();
    }

    // ---- Commands -------------------------------------------------------------------------

    @Override
    public boolean brake() {
        return requestMode(FlightMode.BRAKE, new CompletableFuture<>());
    }

    @Override
    public boolean goTo(UtmPoint target) {
        List<Runnable> after = new ArrayList<>();
        boolean handed;
        synchronized (lock) {
            if (!linkUp || projection == null) {
                return false;
            }
            GeoPoint geo = projection.toGeo(target);
            if (mode == FlightMode.GUIDED && modes.wanted() == null) {
                guidedTarget = geo;
                guidedSends = 0;
                handed = sendGuidedTarget();
            } else {
                handed = requestModeLocked(FlightMode.GUIDED, new CompletableFuture<>(), after);
                guidedTarget = geo;  // sent once the heartbeat shows GUIDED (notes §2.5)
                guidedSends = 0;
            }
        }
        after.forEach(Runnable::run);
        return handed;
    }

    @Override
    public boolean resumeMission() {
        return requestMode(FlightMode.AUTO, new CompletableFuture<>());
    }

    @Override
    public boolean land() {
        return requestMode(FlightMode.LAND, new CompletableFuture<>());
    }

    @Override
    public boolean returnToLaunch() {
        return requestMode(FlightMode.RTL, new CompletableFuture<>());
    }

    @Override
    public boolean loiter() {
        return requestMode(FlightMode.LOITER, new CompletableFuture<>());
    }

    @Override
    public boolean arm() {
        return handed(command(CMD_ARM_DISARM, 1));
    }

    /** Starts the mission with MAV_CMD_MISSION_START (notes §2.4: params 1 and 2 must be 0). */
    @Override
    public boolean startMission() {
        return handed(command(CMD_MISSION_START, 0, 0));
    }

    /**
     * Plans {@code speed} [m/s]: sent at once in AUTO, GUIDED or RTL (the modes ArduCopter 4.x
     * takes DO_CHANGE_SPEED in), and again after every switch into AUTO, which in 4.x starts
     * at WPNAV_SPEED. Returns false for a speed ArduCopter denies or while the link is down.
     */
    @Override
    public boolean setSpeed(double speed) {
        if (!(speed > 0) || !Double.isFinite(speed)) {
            return false;  // ArduCopter denies a speed <= 0 (notes §2.4)
        }
        FlightMode now;
        synchronized (lock) {
            if (!linkUp) {
                return false;
            }
            plannedSpeed = speed;
            now = mode;
        }
        if (now == FlightMode.AUTO || now == FlightMode.GUIDED || now == FlightMode.RTL) {
            return handed(applySpeed(speed));
        }
        return true;
    }

    /**
     * Plans {@code speed} [m/s] and sends DO_CHANGE_SPEED now, with its result: ACCEPTED only
     * in a mode that takes it (AUTO, GUIDED, RTL in ArduCopter 4.x; any mode in 3.5.7).
     */
    public CompletableFuture<CommandResult> applySpeed(double speed) {
        synchronized (lock) {
            plannedSpeed = speed;
        }
        return command(CMD_CHANGE_SPEED, 1, (float) speed, -1, 0);
    }

    /**
     * Asks for {@code wanted}; the future completes when the heartbeat confirms it, or fails
     * with the reason after the retries or a refusal.
     */
    public CompletableFuture<FlightMode> changeMode(FlightMode wanted) {
        CompletableFuture<FlightMode> result = new CompletableFuture<>();
        requestMode(wanted, result);
        return result;
    }

    /** Takes off to {@code altitude} [m above home] (NAV_TAKEOFF; armed, GUIDED, landed). */
    public CompletableFuture<CommandResult> takeoff(double altitude) {
        return command(CMD_TAKEOFF, 0, 0, 0, 0, 0, 0, (float) altitude);
    }

    /** Arms ({@code true}) or disarms the motors, with the command's result. */
    public CompletableFuture<CommandResult> armDisarm(boolean arm) {
        return command(CMD_ARM_DISARM, arm ? 1 : 0);
    }

    /**
     * Sends COMMAND_LONG {@code command} with up to seven {@code params}, resent until its
     * COMMAND_ACK; the future has the result ({@link CommandResult#LINK_DOWN} at once while
     * the link is down).
     */
    public CompletableFuture<CommandResult> command(int command, float... params) {
        List<PendingCommands.Done> done = new ArrayList<>();
        CompletableFuture<CommandResult> f;
        synchronized (lock) {
            if (!linkUp) {
                return CompletableFuture.completedFuture(CommandResult.LINK_DOWN);
            }
            f = commands.send(vehicle, command, params, clock.nanoTime(), done);
        }
        finishCommands(done);
        return f;
    }

    /**
     * Uploads {@code items} (home first, as {@link MissionItems#forUpload} builds them); the
     * future has the report or fails with a {@link MissionTransferException}.
     */
    public CompletableFuture<UploadReport> uploadMission(List<MavMissionItem> items) {
        List<Runnable> after = new ArrayList<>();
        MissionUpload upload;
        synchronized (lock) {
            Optional<String> busy = transferBlocked();
            if (busy.isPresent()) {
                return CompletableFuture.failedFuture(new MissionTransferException(
                        "mission upload failed: " + busy.get()));
            }
            upload = new MissionUpload(vehicle, items, link::send);
            transfer = upload;
            upload.start(clock.nanoTime(), after);
        }
        after.forEach(Runnable::run);
        return upload.result().whenComplete((report, error) -> {
            if (error == null) {
                synchronized (lock) {
                    lastReachedSeq = 0;  // a new mission: nothing of it reached yet
                }
            }
        });
    }

    /** Downloads the flight controller's mission, home first. */
    public CompletableFuture<List<MavMissionItem>> downloadMission() {
        List<Runnable> after = new ArrayList<>();
        MissionDownload download;
        synchronized (lock) {
            Optional<String> busy = transferBlocked();
            if (busy.isPresent()) {
                return CompletableFuture.failedFuture(new MissionTransferException(
                        "mission download failed: " + busy.get()));
            }
            download = new MissionDownload(vehicle, link::send);
            transfer = download;
            download.start(clock.nanoTime(), after);
        }
        after.forEach(Runnable::run);
        return download.result();
    }

    /** Stops the control thread and closes the link. */
    @Override
    public void close() {
        ScheduledExecutorService t;
        synchronized (this) {
            t = ticker;
        }
        if (t != null) {
            t.shutdownNow();
        }
        link.close();
    }

    // ---- Internals ------------------------------------------------------------------------

    private Optional<String> transferBlocked() {
        if (!linkUp) {
            return Optional.of("the link is down");
        }
        if (transfer != null && !transfer.finished()) {
            return Optional.of("another mission transfer is in progress");
        }
        return Optional.empty();
    }

    private boolean requestMode(FlightMode wanted, CompletableFuture<FlightMode> result) {
        List<Runnable> after = new ArrayList<>();
        boolean handed;
        synchronized (lock) {
            handed = requestModeLocked(wanted, result, after);
        }
        after.forEach(Runnable::run);
        return handed;
    }

    private boolean requestModeLocked(FlightMode wanted, CompletableFuture<FlightMode> result,
            List<Runnable> after) {
        if (!linkUp) {
            result.completeExceptionally(new ModeChanger.ModeChangeException(wanted,
                    "link down"));
            return false;
        }
        if (wanted != FlightMode.GUIDED) {
            guidedTarget = null;
        }
        List<ModeChanger.Outcome> done = new ArrayList<>();
        boolean handed = modes.request(vehicle, wanted, mode, clock.nanoTime(), result, done);
        finishModes(done, clock.nanoTime(), after);
        return handed;
    }

    private static boolean handed(CompletableFuture<CommandResult> f) {
        return !(f.isDone() && f.join() == CommandResult.LINK_DOWN);
    }

    private boolean sendGuidedTarget() {
        guidedSends++;
        return link.send(SetPositionTargetGlobalInt.builder()
                .targetSystem(vehicle.systemId())
                .targetComponent(vehicle.componentId())
                .coordinateFrame(MavFrame.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT)
                .typeMask(EnumValue.create(POSITION_ONLY))
                .latInt((int) Math.round(guidedTarget.latitudeDeg() * 1e7))
                .lonInt((int) Math.round(guidedTarget.longitudeDeg() * 1e7))
                .alt((float) guidedTarget.altitude())
                .build());
    }

    private void finishModes(List<ModeChanger.Outcome> done, long now, List<Runnable> after) {
        for (ModeChanger.Outcome o : done) {
            after.add(o::complete);
            if (!o.confirmed()) {
                CopterEvent e = new CopterEvent.ModeNotConfirmed(now, o.wanted(), o.reason());
                after.add(() -> emit(e));
            }
        }
    }

    private void finishCommands(List<PendingCommands.Done> done) {
        long now = clock.nanoTime();
        for (PendingCommands.Done d : done) {
            d.complete();
            emit(new CopterEvent.CommandDone(now, d.command(), d.result()));
        }
    }

    private void emit(CopterEvent e) {
        for (Consumer<CopterEvent> l : eventListeners) {
            try {
                l.accept(e);
            } catch (RuntimeException ex) {
                LOG.log(System.Logger.Level.WARNING, "event listener failed on " + e, ex);
            }
        }
    }

    /** Handles {@code m} as if the link had delivered it (the MAVLink fuzz harnesses). */
    void receive(InboundMessage m) {
        onMessage(m);
    }

    private void onMessage(InboundMessage m) {
        List<Runnable> after = new ArrayList<>();
        List<PendingCommands.Done> commandsDone = new ArrayList<>();
        Telemetry sample = null;
        synchronized (lock) {
            long now = clock.nanoTime();
            Object p = m.payload();
            if (p instanceof Heartbeat hb) {
                onHeartbeat(m, hb, now, after);
            } else if (vehicle != null && m.systemId() == vehicle.systemId()
                    && m.componentId() == vehicle.componentId()) {
                sample = onVehicleMessage(p, now, after, commandsDone);
            }
        }
        finishCommands(commandsDone);
        after.forEach(Runnable::run);
        if (sample != null) {
            for (Consumer<Telemetry> l : telemetryListeners) {
                try {
                    l.accept(sample);
                } catch (RuntimeException ex) {
                    // One failing listener (a logger) must not keep the sample from the others,
                    // the protocol among them (issue 23, attack 3).
                    LOG.log(System.Logger.Level.WARNING, "telemetry listener failed", ex);
                }
            }
        }
    }

    private void onHeartbeat(InboundMessage m, Heartbeat hb, long now, List<Runnable> after) {
        if (Enums.value(hb.autopilot())
                == EnumValue.of(MavAutopilot.MAV_AUTOPILOT_INVALID).value()) {
            return;  // a ground station, a companion computer or a gimbal, not the autopilot
        }
        if (vehicle == null) {
            if (config.vehicleSystemId() != 0 && m.systemId() != config.vehicleSystemId()) {
                return;
            }
            vehicle = new VehicleId(m.systemId(), m.componentId());
            LOG.log(System.Logger.Level.INFO, "flight controller: system " + m.systemId()
                    + ", component " + m.componentId());
        } else if (m.systemId() != vehicle.systemId()
                || m.componentId() != vehicle.componentId()) {
            return;
        }
        heartbeats++;
        steadyHeartbeats = linkUp && now - lastHeartbeat <= STEADY_GAP
                ? steadyHeartbeats + 1 : 1;
        steady |= steadyHeartbeats >= STEADY_HEARTBEATS;
        lastHeartbeat = now;
        silentSince = now;
        FlightMode newMode = FlightMode.fromCustomMode(hb.customMode());
        armed = (Enums.value(hb.baseMode(), 0) & SAFETY_ARMED) != 0;
        if (newMode != mode) {
            CopterEvent e = new CopterEvent.ModeChanged(now, mode, newMode);
            after.add(() -> emit(e));
            if (newMode == FlightMode.AUTO && !Double.isNaN(plannedSpeed)) {
                speedTries = 0;
                speedOutcome = null;
                speedDueAt = now;  // ArduCopter 4.x starts AUTO at WPNAV_SPEED
            } else if (newMode != FlightMode.AUTO) {
                speedDueAt = Long.MAX_VALUE;
            }
            mode = newMode;
        }
        List<ModeChanger.Outcome> done = new ArrayList<>();
        modes.onHeartbeat(newMode, done);
        finishModes(done, now, after);
        if (!linkUp) {
            linkUp = true;
            CopterEvent e = new CopterEvent.LinkChanged(now, true, "heartbeat from system "
                    + vehicle.systemId());
            after.add(() -> emit(e));
            requestStreams(now);
            requestHome(now);
        }
        if (guidedTarget != null) {
            if (mode == FlightMode.GUIDED && guidedSends < GUIDED_TARGET_SENDS) {
                sendGuidedTarget();  // no ACK for targets: a few repeats cover a lost one
            } else if (mode != FlightMode.GUIDED && modes.wanted() != FlightMode.GUIDED) {
                guidedTarget = null;  // the pilot or a failsafe chose another mode
            }
        }
    }

    private Telemetry onVehicleMessage(Object p, long now, List<Runnable> after,
            List<PendingCommands.Done> commandsDone) {
        if (p instanceof GlobalPositionInt g) {
            return onPosition(g, now);
        } else if (p instanceof GpsRawInt gps) {
            gpsFixType = Enums.value(gps.fixType());
            lastGpsRaw = now;
        } else if (p instanceof SysStatus s) {
            battery = s.batteryRemaining() < 0 ? OptionalDouble.empty()
                    : OptionalDouble.of(Math.min(100, s.batteryRemaining()) / 100.0);
        } else if (p instanceof HomePosition h) {
            onHome(h);
        } else if (p instanceof CommandAck ack) {
            CommandResult r = CommandResult.fromMavResult(Enums.value(ack.result()));
            int command = Enums.value(ack.command());
            commands.onAck(command, r, now, commandsDone);
            List<ModeChanger.Outcome> done = new ArrayList<>();
            modes.onAck(vehicle, command, r, now, done);
            finishModes(done, now, after);
        } else if (p instanceof MissionCurrent c) {
            missionCurrent = c.seq();
        } else if (p instanceof MissionItemReached r) {
            lastReachedSeq = r.seq();
            CopterEvent e = new CopterEvent.ItemReached(now, r.seq());
            after.add(() -> emit(e));
        } else if (p instanceof Statustext s) {
            String text = s.text() == null ? "" : s.text().trim();
            if (text.startsWith("PreArm:") || text.startsWith("Arm:")) {
                lastArmingText = text;
            }
            CopterEvent e = new CopterEvent.StatusText(now, Enums.value(s.severity()), text);
            after.add(() -> emit(e));
        } else if (p instanceof EkfStatusReport r) {
            ekfFlags = Enums.value(r.flags(), 0);
        } else if (p instanceof SystemTime t) {
            onAutopilotTime(t.timeBootMs(), now, after);
        } else if (p instanceof MissionRequest || p instanceof MissionRequestInt
                || p instanceof MissionAck || p instanceof MissionCount
                || p instanceof MissionItemInt) {
            if (transfer != null) {
                transfer.onMessage(p, now, after);
            }
        }
        return null;
    }

    private void onAutopilotTime(long bootMillis, long now, List<Runnable> after) {
        if (lastBootMillis != Long.MIN_VALUE
                && bootMillis < lastBootMillis - AutopilotClock.REBOOT_STEP_MILLIS) {
            reboots++;
            CopterEvent e = new CopterEvent.Rebooted(now, lastBootMillis, bootMillis);
            after.add(() -> emit(e));
            ekfFlags = -1;  // what it knew went with the reboot
            requestStreams(now);
        }
        lastBootMillis = bootMillis;
        after.add(() -> {
            for (LongConsumer l : timeListeners) {
                l.accept(bootMillis);
            }
        });
    }

    private void onHome(HomePosition h) {
        double lat = h.latitude() / 1e7;
        double lon = h.longitude() / 1e7;
        if (Math.abs(lat) > 90 || Math.abs(lon) > 180 || (lat == 0 && lon == 0)) {
            return;  // not set yet
        }
        home = new GeoPoint(lat, lon, h.altitude() / 1000.0);
        if (projection == null) {
            projection = UtmProjection.forHome(home);  // fixed for the run (reference Decision 4)
        }
    }

    private Telemetry onPosition(GlobalPositionInt g, long now) {
        lastPosition = now;
        double lat = g.lat() / 1e7;
        double lon = g.lon() / 1e7;
        if (projection == null || Math.abs(lat) > 90 || Math.abs(lon) > 180
                || (lat == 0 && lon == 0)) {
            return null;  // no home yet, or no position (ArduPilot sends 0,0 without a fix)
        }
        double north = g.vx() / 100.0;
        double east = g.vy() / 100.0;
        double speed = Math.hypot(north, east);
        if (g.hdg() != NO_HEADING) {
            heading = Math.toRadians(g.hdg() / 100.0);
        } else if (speed > 0.5) {
            double h = Math.atan2(east, north);
            heading = h < 0 ? h + 2 * Math.PI : h;
        }
        UtmPoint position;
        try {
            position = projection.toUtm(new GeoPoint(lat, lon, g.relativeAlt() / 1000.0));
        } catch (IllegalArgumentException farOff) {
            // A position the run's UTM zone cannot hold (a corrupt or foreign fix, found by
            // MavlinkMessageFuzzTest): drop the sample, keep the last good one.
            badPositions++;
            return null;
        }
        telemetry = new Telemetry(now, position, speed, -g.vz() / 100.0, heading, mode, armed,
                lastReachedSeq, battery);
        return telemetry;
    }

    private void requestStreams(long now) {
        streamsRequestedAt = now;
        streamRequests++;
        long positionUs = Math.round(positionPeriod / 1000.0);
        int[] ids = {MSG_GLOBAL_POSITION_INT, MSG_GPS_RAW_INT, MSG_SYS_STATUS,
            MSG_MISSION_CURRENT, MSG_HOME_POSITION, MSG_SYSTEM_TIME, MSG_EKF_STATUS_REPORT};
        long[] intervalsUs = {positionUs, 1_000_000, 1_000_000, 1_000_000, 5_000_000,
            1_000_000, 1_000_000};
        for (int i = 0; i < ids.length; i++) {
            link.send(PendingCommands.commandLong(vehicle, CMD_SET_MESSAGE_INTERVAL, 0, ids[i],
                    intervalsUs[i]));
        }
        // The stream groups too, for firmware that ignores SET_MESSAGE_INTERVAL (notes §6).
        int rate = (int) Math.max(1, Math.round(config.positionRate()));
        link.send(dataStream(STREAM_POSITION, rate));
        link.send(dataStream(STREAM_EXTENDED_STATUS, 1));
        link.send(dataStream(STREAM_EXTRA3, 1));  // SYSTEM_TIME and EKF_STATUS_REPORT
    }

    private RequestDataStream dataStream(int stream, int rate) {
        return RequestDataStream.builder()
                .targetSystem(vehicle.systemId())
                .targetComponent(vehicle.componentId())
                .reqStreamId(stream)
                .reqMessageRate(rate)
                .startStop(1)
                .build();
    }

    private void requestHome(long now) {
        homeRequestedAt = now;
        link.send(PendingCommands.commandLong(vehicle, CMD_GET_HOME_POSITION, 0));
        link.send(PendingCommands.commandLong(vehicle, CMD_REQUEST_MESSAGE, 0,
                MSG_HOME_POSITION));
    }

    private void tickSafely() {
        try {
            tick();
        } catch (RuntimeException e) {
            LOG.log(System.Logger.Level.ERROR, "MAVLink control tick failed", e);
        }
    }

    private void tick() {
        List<Runnable> after = new ArrayList<>();
        List<PendingCommands.Done> commandsDone = new ArrayList<>();
        synchronized (lock) {
            long now = clock.nanoTime();
            if (now - lastGcsHeartbeat >= SECOND) {
                lastGcsHeartbeat = now;
                link.send(Heartbeat.builder()
                        .type(MavType.MAV_TYPE_GCS)
                        .autopilot(MavAutopilot.MAV_AUTOPILOT_INVALID)
                        .systemStatus(MavState.MAV_STATE_ACTIVE)
                        .mavlinkVersion(3)
                        .build());
            }
            long timeout = steady ? heartbeatTimeout : bootHeartbeatTimeout;
            if (linkUp && now - lastHeartbeat > timeout) {
                loseLink(now, String.format(java.util.Locale.ROOT, "no heartbeat for %.1f s",
                        (now - lastHeartbeat) / 1e9), after, commandsDone);
            }
            if (!linkUp) {
                reopenIfSilent(now);
            } else {
                List<ModeChanger.Outcome> done = new ArrayList<>();
                modes.tick(vehicle, now, done);
                finishModes(done, now, after);
                commands.tick(vehicle, now, commandsDone);
                if (transfer != null) {
                    transfer.tick(now, after);
                }
                // The flight controller may have rebooted, or ignored a request while it
                // booted: positions or GPS status (1 Hz) that stop or never come are asked
                // for again.
                if ((now - lastPosition > 3 * positionPeriod + SECOND
                        || now - lastGpsRaw > 3 * SECOND)
                        && now - streamsRequestedAt > 2 * SECOND) {
                    requestStreams(now);
                }
                if (home == null && now - homeRequestedAt > 2 * SECOND) {
                    requestHome(now);
                }
                keepSpeed(now, commandsDone);
            }
        }
        finishCommands(commandsDone);
        after.forEach(Runnable::run);
    }

    /** Sends the planned speed when AUTO has started, again after a refusal (3 tries). */
    private void keepSpeed(long now, List<PendingCommands.Done> commandsDone) {
        if (now < speedDueAt || mode != FlightMode.AUTO || Double.isNaN(plannedSpeed)
                || (speedSent != null && !speedSent.isDone())) {
            return;
        }
        speedTries++;
        speedDueAt = now + SECOND;
        double speed = plannedSpeed;
        CompletableFuture<CommandResult> f = commands.send(vehicle, CMD_CHANGE_SPEED,
                new float[] {1, (float) speed, -1, 0}, now, commandsDone);
        speedSent = f;
        f.thenAccept(r -> {
            CopterEvent refused = null;
            synchronized (lock) {
                if (r == CommandResult.ACCEPTED) {
                    speedDueAt = Long.MAX_VALUE;
                    speedOutcome = r;
                } else if (speedTries >= SPEED_TRIES) {
                    speedDueAt = Long.MAX_VALUE;
                    speedOutcome = r;
                    refused = new CopterEvent.SpeedNotApplied(clock.nanoTime(), speed, r);
                }
            }
            if (refused != null) {
                emit(refused);
            }
        });
    }

    private void reopenIfSilent(long now) {
        if (link.spec().reopenWhenSilent() && link.connected()
                && now - silentSince > reopenAfter) {
            silentSince = now;
            reopens++;
            link.reopen(String.format(java.util.Locale.ROOT, "no heartbeat for %.1f s",
                    reopenAfter / 1e9));
        }
    }

    private void loseLink(long now, String reason, List<Runnable> after,
            List<PendingCommands.Done> commandsDone) {
        linkUp = false;
        steady = false;
        steadyHeartbeats = 0;
        linkLosses++;
        CopterEvent e = new CopterEvent.LinkChanged(now, false, reason);
        after.add(() -> emit(e));
        List<ModeChanger.Outcome> done = new ArrayList<>();
        modes.fail("link lost", done);
        finishModes(done, now, after);
        commands.failAll(CommandResult.LINK_DOWN, commandsDone);
        if (transfer != null) {
            transfer.fail("link lost (" + reason + ")", after);
        }
    }

    /** Takes the link's callbacks to the copter. */
    private final class LinkHandler implements MavlinkLink.Handler {
        @Override
        public void onMessage(InboundMessage message) {
            MavlinkCopter.this.onMessage(message);
        }

        @Override
        public void onConnected(String description) {
            LOG.log(System.Logger.Level.INFO, "link open: " + description);
            synchronized (lock) {
                silentSince = clock.nanoTime();
            }
        }

        @Override
        public void onDisconnected(String reason) {
            List<Runnable> after = new ArrayList<>();
            List<PendingCommands.Done> commandsDone = new ArrayList<>();
            synchronized (lock) {
                if (linkUp) {
                    loseLink(clock.nanoTime(), "link closed: " + reason, after, commandsDone);
                }
            }
            finishCommands(commandsDone);
            after.forEach(Runnable::run);
        }
    }
}
