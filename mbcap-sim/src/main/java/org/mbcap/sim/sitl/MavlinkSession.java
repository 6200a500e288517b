package org.mbcap.sim.sitl;

import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.MavlinkMessage;
import io.dronefleet.mavlink.ardupilotmega.ArdupilotmegaDialect;
import io.dronefleet.mavlink.common.CommandInt;
import io.dronefleet.mavlink.common.CommandLong;
import io.dronefleet.mavlink.common.FileTransferProtocol;
import io.dronefleet.mavlink.common.MavMissionResult;
import io.dronefleet.mavlink.common.MavResult;
import io.dronefleet.mavlink.common.MavSeverity;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionClearAll;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionItem;
import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.MissionRequestInt;
import io.dronefleet.mavlink.common.MissionRequestList;
import io.dronefleet.mavlink.common.MissionSetCurrent;
import io.dronefleet.mavlink.common.ParamRequestList;
import io.dronefleet.mavlink.common.ParamRequestRead;
import io.dronefleet.mavlink.common.ParamSet;
import io.dronefleet.mavlink.common.RequestDataStream;
import io.dronefleet.mavlink.common.SetMode;
import io.dronefleet.mavlink.common.SetPositionTargetGlobalInt;
import io.dronefleet.mavlink.common.SetPositionTargetLocalNed;
import io.dronefleet.mavlink.common.Timesync;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.util.EnumValue;
import java.io.BufferedInputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.OutputStream;
import java.net.Socket;
import java.net.SocketException;
import java.util.List;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Consumer;
import org.mbcap.runtime.Clock;
import org.mbcap.uav.mavlink.Tlog;

/**
 * One ground-station connection to a virtual copter: a reader thread that parses MAVLink2 with
 * io.dronefleet.mavlink and hands each message to the copter, a writer thread that sends what
 * the copter and the scheduler queue, and this link's own stream rates and heartbeat (ArduPilot
 * keeps rates per link). Bad input (garbage, truncated frames, unknown ids, bad CRCs) is skipped
 * and counted in {@link LinkStats}; a message that cannot be handled is counted and logged in
 * one line; neither ends the session. It ends when the peer closes or the server stops.
 *
 * <p>As the copter's firmware does ({@link FirmwareProfile}): frames in MAVLink1 or 2, nothing
 * at all while the copter boots or is in its boot's silence (what comes in then is not
 * answered), the banner with the first heartbeat, and SET_MODE acknowledged or not.
 */
public final class MavlinkSession implements Link, AutoCloseable {

    /** Outgoing messages waiting for a slow peer before new ones are dropped. */
    static final int QUEUE_CAPACITY = 4096;
    /** MAV_COMP_ID_AUTOPILOT1. */
    static final int COMPONENT_ID = 1;
    private static final long HEARTBEAT_PERIOD = 1_000_000_000L;
    private static final String MISSION_REQUEST_WARNING = "got MISSION_REQUEST; use "
            + "MISSION_REQUEST_INT!";
    private static final String MISSION_ITEM_WARNING = "got MISSION_ITEM; GCS should send "
            + "MISSION_ITEM_INT";

    private final Socket socket;
    private final Tlog tlog;
    private final SitlCopter copter;
    private final Clock clock;
    private final Consumer<String> log;
    private final Consumer<MavlinkSession> onClosed;
    private final String name;
    private final LinkStats stats = new LinkStats();
    private final StreamScheduler streams = new StreamScheduler();
    private final CommandHandler commands;
    private final BlockingQueue<Object> outbox = new ArrayBlockingQueue<>(QUEUE_CAPACITY);
    private final MavlinkConnection connection;
    private final FrameWriter frames;
    private final Thread reader;
    private final Thread writer;
    private final AtomicBoolean closed = new AtomicBoolean();
    private long nextHeartbeat = Long.MIN_VALUE;
    private boolean warnedRequest;
    private boolean warnedItem;
    private boolean bannered;

    /**
     * Wraps a connected socket; {@link #start} begins the exchange.
     *
     * @param socket the connection
     * @param copter the vehicle it talks to
     * @param clock the vehicle clock
     * @param log where the one-line reports go
     * @param onClosed told once when the session ends
     */
    public MavlinkSession(Socket socket, SitlCopter copter, Clock clock, Consumer<String> log,
            Consumer<MavlinkSession> onClosed) throws IOException {
        this(socket, copter, clock, log, onClosed, null);
    }

    /**
     * Wraps a connected socket whose every frame, in and out, also goes to {@code tlog} (none
     * if null); {@link #start} begins the exchange.
     */
    public MavlinkSession(Socket socket, SitlCopter copter, Clock clock, Consumer<String> log,
            Consumer<MavlinkSession> onClosed, Tlog tlog) throws IOException {
        this.socket = socket;
        this.tlog = tlog;
        this.copter = copter;
        this.clock = clock;
        this.log = log;
        this.onClosed = onClosed;
        this.name = "sysid " + copter.systemId() + " link " + socket.getRemoteSocketAddress();
        socket.setTcpNoDelay(true);
        // Frames out, MAVLink2 through the connection or MAVLink1 through FrameWriter, are
        // each written whole in one call: the tee logs every one.
        OutputStream link = tlog == null ? socket.getOutputStream()
                : tlog.tee(socket.getOutputStream());
        this.connection = MavlinkConnection.builder(new CountingInputStream(
                new BufferedInputStream(socket.getInputStream()), stats),
                link).defaultDialect(new ArdupilotmegaDialect()).build();
        this.frames = new FrameWriter(connection, link, copter.firmware().mavlink1());
        this.commands = new CommandHandler(copter, streams, this);
        this.reader = new Thread(this::readLoop, "sitl-" + copter.systemId() + "-read-"
                + socket.getPort());
        this.writer = new Thread(this::writeLoop, "sitl-" + copter.systemId() + "-write-"
                + socket.getPort());
        reader.setDaemon(true);
        writer.setDaemon(true);
    }

    /** Starts reading and writing; the first connection starts the copter's boot. */
    public void start() {
        copter.connected(clock.nanoTime());
        copter.attach(this);
        writer.start();
        reader.start();
        log.accept("sitl: " + name + " connected");
    }

    /** Returns what this link received and dropped so far. */
    public LinkStats stats() {
        return stats;
    }

    /** Tells whether the session has ended. */
    public boolean isClosed() {
        return closed.get();
    }

    @Override
    public void send(Object payload) {
        if (closed.get()) {
            return;
        }
        if (!outbox.offer(payload)) {
            stats.countDropped();
        }
    }

    /**
     * Queues the heartbeat (1 Hz, whatever the stream rates) and the telemetry due at vehicle
     * time {@code now}; called by the scheduler thread only.
     */
    public void tick(long now) {
        List<StreamedMessage> due = streams.due(now);
        if (copter.silent(now)) {
            return;  // booting, or the boot's silence: nothing at all (arducopter-measured §7)
        }

        boolean heartbeat = now >= nextHeartbeat;
        if (heartbeat) {
            // Keep the 1 Hz cadence; after a held-up tick, one heartbeat, not a burst.
            long next = nextHeartbeat == Long.MIN_VALUE ? now : nextHeartbeat;
            next += HEARTBEAT_PERIOD;
            nextHeartbeat = next <= now ? now + HEARTBEAT_PERIOD : next;
        }
        if (!heartbeat && due.isEmpty()) {
            return;
        }
        VehicleState s = copter.state();
        if (heartbeat) {
            send(TelemetryMessages.heartbeat(s));
        }
        if (!bannered) {  // after the heartbeat, which tells a client who speaks
            bannered = true;
            VehicleIdentity.banner(copter.firmware(), copter.usingGps()).forEach(this::send);
        }
        for (StreamedMessage m : due) {
            Object message = TelemetryMessages.encode(m, s, copter.firmware());
            if (message != null) {
                send(message);
            }
        }
    }

    @Override
    public void close() {
        if (!closed.compareAndSet(false, true)) {
            return;
        }
        copter.detach(this);
        try {
            socket.close();
        } catch (IOException e) {
            log.accept("sitl: " + name + ": cannot close the socket: " + e.getMessage());
        }
        writer.interrupt();
        log.accept("sitl: " + name + " closed: " + stats.summary());
        onClosed.accept(this);
    }

    // ---- the threads ----------------------------------------------------------------------

    private void writeLoop() {
        try {
            while (!closed.get()) {
                Object payload = outbox.take();
                frames.send(copter.systemId(), COMPONENT_ID, payload);
                stats.countSent();
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (IOException e) {
            close();
        }
    }

    private void readLoop() {
        try {
            while (!closed.get()) {
                MavlinkMessage<?> m;
                try {
                    m = connection.next();
                } catch (EOFException | SocketException e) {
                    break;
                } catch (RuntimeException e) {
                    // A frame with a valid CRC whose payload the library cannot decode: skip it.
                    stats.countFailed();
                    log.accept("sitl: " + name + ": undecodable frame skipped: " + e);
                    continue;
                }
                stats.countFrame(m.getRawBytes().length);
                if (tlog != null) {
                    tlog.write(m.getRawBytes(), 0, m.getRawBytes().length);
                }
                try {
                    dispatch(m);
                } catch (RuntimeException e) {
                    stats.countFailed();
                    log.accept("sitl: " + name + ": cannot handle "
                            + m.getPayload().getClass().getSimpleName() + ": " + e);
                }
            }
        } catch (IOException e) {
            if (!closed.get()) {
                log.accept("sitl: " + name + ": read failed: " + e.getMessage());
            }
        } finally {
            close();
        }
    }

    // ---- dispatch --------------------------------------------------------------------------

    private void dispatch(MavlinkMessage<?> m) {
        Object p = m.getPayload();
        Sender from = new Sender(this, m.getOriginSystemId(), m.getOriginComponentId());
        long now = clock.nanoTime();
        if (p instanceof Heartbeat || copter.silent(now)) {
            return;
        }
        if (p instanceof CommandLong c) {
            if (forUs(c.targetSystem(), c.targetComponent())) {
                send(commands.handle(from, c, now));
            }
        } else if (p instanceof CommandInt c) {
            if (forUs(c.targetSystem(), c.targetComponent())) {
                send(commands.handle(from, c, now));
            }
        } else if (p instanceof RequestDataStream r) {
            if (forUs(r.targetSystem(), r.targetComponent())) {
                streams.requestDataStream(r.reqStreamId(), r.reqMessageRate(),
                        r.startStop() != 0, now);
            }
        } else if (p instanceof SetMode s) {
            if (forUs(s.targetSystem(), 0)) {
                MavResult r = (value(s.baseMode()) & ModeRules.CUSTOM_MODE_ENABLED) != 0
                        ? copter.setMode(s.customMode()) : MavResult.MAV_RESULT_UNSUPPORTED;
                if (copter.firmware().acksSetMode()) {
                    send(CommandHandler.ack(from, 11, r));  // 3.5.7 acknowledges, 4.7 does not
                }
            }
        } else if (p instanceof ParamRequestList r) {
            if (forUs(r.targetSystem(), r.targetComponent())) {
                for (int i = 0; i < copter.parameterCount(); i++) {
                    copter.parameter(i).ifPresent(this::send);
                }
            }
        } else if (p instanceof ParamRequestRead r) {
            if (forUs(r.targetSystem(), r.targetComponent())) {
                (r.paramIndex() >= 0 ? copter.parameter(r.paramIndex())
                        : copter.parameter(paramName(r.paramId()))).ifPresent(this::send);
            }
        } else if (p instanceof ParamSet s) {
            if (forUs(s.targetSystem(), s.targetComponent())) {
                copter.setParameter(paramName(s.paramId()), s.paramValue());
            }
        } else if (p instanceof SetPositionTargetGlobalInt t) {
            if (forUs(t.targetSystem(), t.targetComponent())) {
                guided(GuidedTarget.of(t, copter));
            }
        } else if (p instanceof SetPositionTargetLocalNed t) {
            if (forUs(t.targetSystem(), t.targetComponent())) {
                guided(GuidedTarget.of(t, copter));
            }
        } else if (p instanceof FileTransferProtocol f) {
            if (copter.firmware().mavlinkFtp() && forUs(f.targetSystem(), f.targetComponent())) {
                send(FtpRefusal.answer(f, from));
            }
        } else if (p instanceof Timesync t) {
            if (t.tc1() == 0) {
                send(Timesync.builder().tc1(now).ts1(t.ts1()).targetSystem(from.systemId())
                        .targetComponent(from.componentId()).build());
            }
        } else if (!dispatchMission(p, from)) {
            stats.countUnhandled();
        }
    }

    /** Handles the mission protocol's messages; false for any other message. */
    private boolean dispatchMission(Object p, Sender from) {
        if (p instanceof MissionCount c) {
            if (forUs(c.targetSystem(), c.targetComponent())) {
                copter.mission((mp, now) -> mp.onCount(from, c.count(), value(c.missionType()),
                        now));
            }
        } else if (p instanceof MissionItemInt i) {
            if (forUs(i.targetSystem(), i.targetComponent())) {
                item(from, i.seq(), i.current(), value(i.missionType()),
                        new MissionItemCodec.Wire(value(i.command()), value(i.frame()),
                                i.param1(), i.param2(), i.param3(), i.param4(), i.x(), i.y(),
                                i.z()));
            }
        } else if (p instanceof MissionItem i) {
            if (forUs(i.targetSystem(), i.targetComponent())) {
                floatItem(from, i);
            }
        } else if (p instanceof MissionRequestInt r) {
            if (forUs(r.targetSystem(), r.targetComponent())) {
                copter.mission((mp, now) -> mp.onRequest(from, r.seq(), value(r.missionType()),
                        true));
            }
        } else if (p instanceof MissionRequest r) {
            if (forUs(r.targetSystem(), r.targetComponent())) {
                if (!warnedRequest) {
                    warnedRequest = true;
                    send(StatusText.of(MavSeverity.MAV_SEVERITY_WARNING,
                            MISSION_REQUEST_WARNING));
                }
                copter.mission((mp, now) -> mp.onRequest(from, r.seq(), value(r.missionType()),
                        false));
            }
        } else if (p instanceof MissionRequestList r) {
            if (forUs(r.targetSystem(), r.targetComponent())) {
                copter.mission((mp, now) -> mp.onRequestList(from, value(r.missionType())));
            }
        } else if (p instanceof MissionClearAll c) {
            if (forUs(c.targetSystem(), c.targetComponent())) {
                copter.mission((mp, now) -> mp.onClearAll(from, value(c.missionType())));
            }
        } else if (p instanceof MissionSetCurrent s) {
            if (forUs(s.targetSystem(), s.targetComponent()) && copter.setCurrent(s.seq())) {
                copter.sendMissionCurrent(this);
            }
        } else {
            return p instanceof MissionAck;
        }
        return true;
    }

    private void floatItem(Sender from, MissionItem i) {
        if (!warnedItem) {
            warnedItem = true;
            send(StatusText.of(MavSeverity.MAV_SEVERITY_WARNING, MISSION_ITEM_WARNING));
        }
        MavMissionResult[] refusal = new MavMissionResult[1];
        MissionItemCodec.Wire w = MissionItemCodec.fromFloat(value(i.command()),
                value(i.frame()), i.param1(), i.param2(), i.param3(), i.param4(), i.x(), i.y(),
                i.z(), refusal);
        if (w == null) {
            send(MissionMessages.ack(from, refusal[0], value(i.missionType())));
            return;
        }
        item(from, i.seq(), i.current(), value(i.missionType()), w);
    }

    /** An item: a guided request ({@code current} 2 or 3) or part of an upload. */
    private void item(Sender from, int seq, int current, int missionType,
            MissionItemCodec.Wire w) {
        if (missionType == 0 && (current == 2 || current == 3)) {
            MissionItemCodec.Stored s = MissionItemCodec.store(w);
            MavMissionResult r = s.result();
            if (s.accepted() && current == 2) {
                r = copter.guidedRequest(s.item()) ? MavMissionResult.MAV_MISSION_ACCEPTED
                        : MavMissionResult.MAV_MISSION_ERROR;
            } else if (s.accepted()) {
                copter.guidedAltitude(s.item());
            }
            send(MissionMessages.ack(from, r, 0));
            return;
        }
        copter.mission((mp, now) -> mp.onItem(from, seq, w, missionType, now));
    }

    private void guided(GuidedTarget t) {
        if (t instanceof GuidedTarget.Position pos) {
            copter.guidedPosition(pos.point());
        } else if (t instanceof GuidedTarget.Hold hold) {
            copter.guidedHold(hold.reason());
        }
    }

    /** Tells whether a message addressed to {@code system}/{@code component} is ours. */
    private boolean forUs(int system, int component) {
        boolean ours = (system == 0 || system == copter.systemId())
                && (component == 0 || component == COMPONENT_ID);
        if (!ours) {
            stats.countNotForUs();
        }
        return ours;
    }

    private static int value(EnumValue<?> e) {
        return e == null ? 0 : e.value();
    }

    private static String paramName(String id) {
        if (id == null) {
            return "";
        }
        int nul = id.indexOf('\0');
        return (nul >= 0 ? id.substring(0, nul) : id).trim();
    }
}
