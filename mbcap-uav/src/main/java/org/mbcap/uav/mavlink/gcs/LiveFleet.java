package org.mbcap.uav.mavlink.gcs;

import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.common.ParamRequestList;
import io.dronefleet.mavlink.common.ParamRequestRead;
import io.dronefleet.mavlink.minimal.Heartbeat;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;
import java.util.function.Supplier;
import org.mbcap.beacon.HeardBeacon;
import org.mbcap.copter.Copter;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.GeoPoint;
import org.mbcap.protocol.ProtocolEvent;
import org.mbcap.protocol.ProtocolListener;
import org.mbcap.runtime.Clock;
import org.mbcap.runtime.UavNode;
import org.mbcap.uav.mavlink.InboundMessage;
import org.mbcap.uav.mavlink.MavlinkCopter;
import org.mbcap.uav.mavlink.MavlinkLink;
import org.mbcap.uav.mavlink.Tlog;

/**
 * UAVs shown live to ground stations, and their telemetry logs (issue 22): one UDP port that
 * carries every UAV with a system id of its own, so one QGroundControl or MAVProxy shows the
 * whole fleet, and one {@code .tlog} per UAV.
 *
 * <p>Per UAV it sends:
 * <ul>
 * <li>an autopilot behind MAVLink ({@link #addMavlink}): every frame the autopilot sends,
 *     unchanged when its system id is the one this UAV has here, re-encoded with that id
 *     otherwise (SITL processes all say 1);</li>
 * <li>a simulated copter without MAVLink ({@link #addSimulated}): what ArduCopter streams,
 *     made from its telemetry (HEARTBEAT at 1 Hz, GPS_RAW_INT, GLOBAL_POSITION_INT, ATTITUDE
 *     and VFR_HUD with every sample);</li>
 * <li>what MBCAP knows, from the companion component (191): each neighbour's newest beacon as
 *     ADSB_VEHICLE, polled every 200 ms of the UAVs' time (each beacon once, while under
 *     2 s old), and each protocol state change as STATUSTEXT ({@link #events}).</li>
 * </ul>
 *
 * <p>From the ground stations only parameter reads (PARAM_REQUEST_LIST, PARAM_REQUEST_READ)
 * go on to an autopilot, as the UAV's own link's requests: they change nothing, and the
 * answers come back with the autopilot's stream. Everything else (mode changes, commands,
 * missions, stream rates) is dropped: the companion computer is the one that commands the
 * autopilot while MBCAP flies, and a second commander on its link would race with the
 * protocol's brake and resume. A ground station with a link of its own to the autopilot (a
 * telemetry radio) commands it as usual.
 *
 * <p>The telemetry log of a MAVLink UAV holds its autopilot link both ways (what the autopilot
 * sent, what the companion sent it) and MBCAP's own messages, in the {@link Tlog} format
 * MAVProxy writes. Thread-safe.
 */
public final class LiveFleet implements AutoCloseable {

    /**
     * What to offer.
     *
     * @param gcs where ground stations listen (none: no live view)
     * @param tlogDir the folder of the telemetry logs, if any
     * @param tlogSuffix added to each log's name {@code uav-<id>}, before {@code .tlog}
     */
    public record Settings(List<GcsEndpoint> gcs, Optional<Path> tlogDir, String tlogSuffix) {

        /** Neither ground stations nor logs. */
        public static final Settings NONE = new Settings(List.of(), Optional.empty(), "");

        /** Copies the list. */
        public Settings {
            gcs = List.copyOf(gcs);
        }

        /** Tells whether anything is asked for. */
        public boolean enabled() {
            return !gcs.isEmpty() || tlogDir.isPresent();
        }
    }

    /** Offers nothing; every method passes through. */
    public static final LiveFleet NONE = new LiveFleet(Settings.NONE, s -> { });

    private static final long POLL_NANOS = 200_000_000L;
    private static final long FRESH_NANOS = 2_000_000_000L;
    private static final long HEARTBEAT_NANOS = 1_000_000_000L;
    private static final int MAX_SYSTEM_ID = 250;

    private final Settings settings;
    private final Consumer<String> log;
    private final Map<Long, Member> members = new ConcurrentHashMap<>();
    private final List<Member> order = new CopyOnWriteArrayList<>();
    private final AtomicLong relayed = new AtomicLong();
    private volatile GcsPort port;
    private volatile Thread poller;
    private volatile boolean closed;

    private LiveFleet(Settings settings, Consumer<String> log) {
        this.settings = settings;
        this.log = log;
    }

    /**
     * Opens the ground-station port (when asked for) and starts the 200 ms poll of the
     * neighbours; {@code log} gets one line per UAV and per problem.
     */
    public static LiveFleet open(Settings settings, Consumer<String> log) throws IOException {
        if (!settings.enabled()) {
            return NONE;
        }
        LiveFleet f = new LiveFleet(settings, log);
        if (!settings.gcs().isEmpty()) {
            f.port = GcsPort.open(settings.gcs(), f::fromGcs);
        }
        Thread t = new Thread(f::pollLoop, "gcs-live");
        t.setDaemon(true);
        f.poller = t;
        t.start();
        return f;
    }

    /** Tells whether anything is offered. */
    public boolean enabled() {
        return settings.enabled();
    }

    /** Returns the ground stations' endpoints. */
    public List<GcsEndpoint> endpoints() {
        return settings.gcs();
    }

    /** Returns how many parameter requests of ground stations went on to an autopilot. */
    public long relayedRequests() {
        return relayed.get();
    }

    /**
     * Adds UAV {@code uavId} flown by {@code copter}: its frames go to the ground stations
     * (as system {@link #systemId}) and to its log. Call before the copter starts, so the log
     * has the link from its first frame.
     *
     * @param keepSystemId send as the autopilot's own system id (a real UAV: one autopilot,
     *     one id), else as a fleet id of its own (from the UAV id when it is 1-250)
     */
    public void addMavlink(long uavId, MavlinkCopter copter, Geo geo, boolean keepSystemId)
            throws IOException {
        if (!enabled()) {
            return;
        }
        Member m = add(uavId, geo, copter, keepSystemId);
        copter.addFrameTap(m);
    }

    /**
     * Adds UAV {@code uavId}, a simulated copter without MAVLink: its telemetry is turned into
     * what ArduCopter streams, booted at {@code clock}'s now.
     */
    public void addSimulated(long uavId, Copter copter, Geo geo, Clock clock) throws IOException {
        if (!enabled()) {
            return;
        }
        Member m = add(uavId, geo, null, false);
        m.simClock = clock;
        m.bootNanos = clock.nanoTime();
        copter.addTelemetryListener(m::onTelemetry);
    }

    /**
     * Returns {@code next} that also tells the ground stations of UAV {@code uavId}'s state
     * changes, as STATUSTEXT ("MBCAP: stand still, risk with UAV 3").
     */
    public ProtocolListener events(long uavId, ProtocolListener next) {
        Member m = members.get(uavId);
        if (m == null) {
            return next;
        }
        return e -> {
            next.onEvent(e);
            if (e instanceof ProtocolEvent.StateChanged c) {
                m.sendOwn(GcsMessages.statusText(c));
            }
        };
    }

    /** Shows the other UAVs of the fleet that {@code node} hears (its clock: {@code clock}). */
    public void watch(long uavId, UavNode node, Clock clock) {
        watch(uavId, node, clock, () -> members.keySet());
    }

    /** Shows the UAVs among {@code neighbours} that {@code node} hears. */
    public void watch(long uavId, UavNode node, Clock clock,
            Supplier<? extends Collection<Long>> neighbours) {
        Member m = members.get(uavId);
        if (m != null) {
            m.nodeClock = clock;
            m.neighbours = neighbours;
            m.node = node;
        }
    }

    /** Returns UAV {@code uavId}'s system id towards the ground stations, if it was added. */
    public Optional<Integer> systemId(long uavId) {
        return Optional.ofNullable(members.get(uavId)).map(Member::systemId);
    }

    /** Returns UAV {@code uavId}'s telemetry log, if there is one. */
    public Optional<Path> tlog(long uavId) {
        return Optional.ofNullable(members.get(uavId)).flatMap(m -> Optional.ofNullable(m.tlog))
                .map(Tlog::file);
    }

    /** Returns one line on what is offered, for the run's output. */
    public String describe() {
        List<String> parts = new ArrayList<>();
        if (!settings.gcs().isEmpty()) {
            StringBuilder b = new StringBuilder("ground stations ");
            for (int i = 0; i < settings.gcs().size(); i++) {
                b.append(i == 0 ? "" : ", ").append(settings.gcs().get(i).text());
            }
            parts.add(b.toString());
        }
        settings.tlogDir().ifPresent(d -> parts.add("telemetry logs in " + d));
        return String.join("; ", parts);
    }

    private synchronized Member add(long uavId, Geo geo, MavlinkCopter copter,
            boolean keepSystemId) throws IOException {
        if (members.containsKey(uavId)) {
            throw new IllegalStateException("UAV " + uavId + " is already shown");
        }
        int sysid = keepSystemId ? 0 : freeSystemId(uavId);
        Tlog tlog = null;
        if (settings.tlogDir().isPresent()) {
            Path file = settings.tlogDir().get().resolve("uav-" + uavId + settings.tlogSuffix()
                    + ".tlog");
            try {
                tlog = Tlog.open(file, log);
            } catch (IOException e) {
                throw new IOException("cannot write the telemetry log " + file + ": "
                        + e.getMessage(), e);
            }
        }
        Member m = new Member(uavId, sysid, geo, copter, tlog);
        members.put(uavId, m);
        order.add(m);
        return m;
    }

    private int freeSystemId(long uavId) {
        List<Integer> taken = new ArrayList<>();
        for (Member m : order) {
            taken.add(m.fixedSystemId);
        }
        if (uavId >= 1 && uavId <= MAX_SYSTEM_ID && !taken.contains((int) uavId)) {
            return (int) uavId;
        }
        for (int s = 1; s <= MAX_SYSTEM_ID; s++) {
            if (!taken.contains(s)) {
                return s;
            }
        }
        throw new IllegalStateException("more than " + MAX_SYSTEM_ID + " UAVs on one ground "
                + "station port");
    }

    /** A ground station's message: parameter reads go on to the autopilot they name. */
    private void fromGcs(InboundMessage message) {
        Object p = message.payload();
        int target;
        if (p instanceof ParamRequestList r) {
            target = r.targetSystem();
        } else if (p instanceof ParamRequestRead r) {
            target = r.targetSystem();
        } else {
            return;
        }
        for (Member m : order) {
            if (m.copter == null || (target != 0 && target != m.systemId())) {
                continue;
            }
            int vehicle = m.copter.vehicleSystemId().orElse(m.vehicleSystemId);
            Object relay = p instanceof ParamRequestList r ? ParamRequestList.builder()
                    .targetSystem(vehicle).targetComponent(r.targetComponent()).build()
                    : ParamRequestRead.builder().targetSystem(vehicle)
                            .targetComponent(((ParamRequestRead) p).targetComponent())
                            .paramId(((ParamRequestRead) p).paramId())
                            .paramIndex(((ParamRequestRead) p).paramIndex()).build();
            if (m.copter.sendToVehicle(relay)) {
                relayed.incrementAndGet();
            }
        }
    }

    private void pollLoop() {
        while (!closed) {
            long sleep = POLL_NANOS;
            for (Member m : order) {
                try {
                    m.poll();
                } catch (RuntimeException e) {
                    log.accept("ground station view of UAV " + m.uavId + ": " + e);
                }
                // 200 ms of the UAVs' time: shorter on the wall when they are sped up.
                Clock c = m.nodeClock != null ? m.nodeClock : m.simClock;
                if (c != null) {
                    sleep = Math.min(sleep, Math.max(1_000_000L, c.wallNanos(POLL_NANOS)));
                }
            }
            try {
                Thread.sleep(sleep / 1_000_000L);
            } catch (InterruptedException e) {
                return;
            }
        }
    }

    @Override
    public void close() {
        if (this == NONE) {
            return;
        }
        closed = true;
        Thread t = poller;
        if (t != null) {
            t.interrupt();
            try {
                t.join(1000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
        GcsPort p = port;
        if (p != null) {
            p.close();
        }
        for (Member m : order) {
            if (m.tlog != null) {
                m.tlog.close();
            }
        }
    }

    /** One UAV as the ground stations see it. */
    private final class Member implements MavlinkLink.FrameTap {
        private final long uavId;
        private final int fixedSystemId;
        private final Geo geo;
        private final MavlinkCopter copter;
        private final Tlog tlog;
        /** MBCAP's messages: to the ground stations and the log. */
        private final MavlinkConnection own;
        /** Re-encoded autopilot frames: to the ground stations only. */
        private final MavlinkConnection relay;
        private final Map<Long, Long> lastSent = new HashMap<>();
        private volatile int vehicleSystemId = 1;
        private volatile UavNode node;
        private volatile Clock nodeClock;
        private volatile Supplier<? extends Collection<Long>> neighbours;
        private volatile Clock simClock;
        private volatile long bootNanos;
        private volatile Telemetry lastTelemetry;
        private long nextHeartbeat = Long.MIN_VALUE;

        Member(long uavId, int fixedSystemId, Geo geo, MavlinkCopter copter, Tlog tlog) {
            this.uavId = uavId;
            this.fixedSystemId = fixedSystemId;
            this.geo = geo;
            this.copter = copter;
            this.tlog = tlog;
            this.own = MavlinkConnection.builder(InputStream.nullInputStream(),
                    new DatagramOut(true)).build();
            this.relay = MavlinkConnection.builder(InputStream.nullInputStream(),
                    new DatagramOut(false)).build();
        }

        int systemId() {
            return fixedSystemId != 0 ? fixedSystemId : vehicleSystemId;
        }

        @Override
        public void fromVehicle(byte[] frame, InboundMessage message) {
            if (message.payload() instanceof Heartbeat && message.componentId() == 1) {
                vehicleSystemId = message.systemId();
            }
            if (tlog != null) {
                tlog.write(frame, 0, frame.length);
            }
            GcsPort p = port;
            if (p == null) {
                return;
            }
            if (fixedSystemId == 0 || message.systemId() == fixedSystemId) {
                p.send(frame, 0, frame.length);
            } else {
                try {
                    relay.send2(fixedSystemId, message.componentId(), message.payload());
                } catch (IOException e) {
                    // DatagramOut does not throw; a lost frame is the ground station's loss.
                }
            }
        }

        @Override
        public void toVehicle(byte[] frame, int offset, int length) {
            if (tlog != null) {
                tlog.write(frame, offset, length);
            }
        }

        void onTelemetry(Telemetry t) {
            lastTelemetry = t;
            sendTelemetry(t, false);
        }

        private void sendTelemetry(Telemetry t, boolean heartbeat) {
            Optional<GeoPoint> at = geo.toGeo(t.position());
            if (at.isEmpty()) {
                return;
            }
            long boot = (simClock.nanoTime() - bootNanos) / 1_000_000;
            for (Object msg : GcsMessages.telemetry(t, at.get(), t.position().z(), boot,
                    heartbeat)) {
                sendAs(GcsMessages.AUTOPILOT_COMPONENT, msg);
            }
        }

        void poll() {
            if (simClock != null) {
                long now = simClock.nanoTime();
                if (now >= nextHeartbeat) {
                    nextHeartbeat = now + HEARTBEAT_NANOS;
                    Telemetry t = lastTelemetry;
                    if (t == null) {
                        sendAs(GcsMessages.AUTOPILOT_COMPONENT, GcsMessages.heartbeat(
                                FlightMode.STABILIZE, false));
                    } else {
                        sendAs(GcsMessages.AUTOPILOT_COMPONENT, GcsMessages.heartbeat(t.mode(),
                                t.armed()));
                    }
                }
            }
            UavNode n = node;
            if (n == null) {
                return;
            }
            long now = nodeClock.nanoTime();
            for (Long id : neighbours.get()) {
                if (id == uavId) {
                    continue;
                }
                Optional<HeardBeacon> heard = n.heardFrom(id);
                if (heard.isEmpty() || heard.get().beacon().points().isEmpty()) {
                    continue;
                }
                HeardBeacon h = heard.get();
                Long last = lastSent.get(id);
                if ((last != null && last == h.receivedAtNanos())
                        || now - h.receivedAtNanos() > FRESH_NANOS) {
                    continue;
                }
                Optional<GeoPoint> at = geo.toGeo(h.beacon().position());
                if (at.isEmpty()) {
                    continue;
                }
                lastSent.put(id, h.receivedAtNanos());
                sendOwn(GcsMessages.adsb(h.beacon(), at.get(),
                        Math.max(0, now - h.receivedAtNanos()) / 1e9));
            }
        }

        void sendOwn(Object payload) {
            sendAs(GcsMessages.COMPANION_COMPONENT, payload);
        }

        private void sendAs(int component, Object payload) {
            try {
                own.send2(systemId(), component, payload);
            } catch (IOException e) {
                // DatagramOut does not throw.
            }
        }

        /** Collects one frame per flush; sends it to the ground stations (and the log). */
        private final class DatagramOut extends OutputStream {
            private final boolean logged;
            private final ByteArrayOutputStream frame = new ByteArrayOutputStream(300);

            DatagramOut(boolean logged) {
                this.logged = logged;
            }

            @Override
            public synchronized void write(int b) {
                frame.write(b);
            }

            @Override
            public synchronized void write(byte[] b, int off, int len) {
                frame.write(b, off, len);
            }

            @Override
            public synchronized void flush() {
                if (frame.size() == 0) {
                    return;
                }
                byte[] f = frame.toByteArray();
                frame.reset();
                GcsPort p = port;
                if (p != null) {
                    p.send(f, 0, f.length);
                }
                if (logged && tlog != null) {
                    tlog.write(f, 0, f.length);
                }
            }
        }
    }
}
