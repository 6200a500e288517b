package org.mbcap.uav.mavlink;

import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.MavlinkMessage;
import io.dronefleet.mavlink.common.CommandAck;
import io.dronefleet.mavlink.common.CommandLong;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.GpsFixType;
import io.dronefleet.mavlink.common.GpsRawInt;
import io.dronefleet.mavlink.common.HomePosition;
import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MavMissionResult;
import io.dronefleet.mavlink.common.MavMissionType;
import io.dronefleet.mavlink.common.MavResult;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionCurrent;
import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.common.MissionItemReached;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.MissionRequestInt;
import io.dronefleet.mavlink.common.MissionRequestList;
import io.dronefleet.mavlink.common.RequestDataStream;
import io.dronefleet.mavlink.common.SetMode;
import io.dronefleet.mavlink.common.SetPositionTargetGlobalInt;
import io.dronefleet.mavlink.common.SysStatus;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import io.dronefleet.mavlink.minimal.MavState;
import io.dronefleet.mavlink.minimal.MavType;
import io.dronefleet.mavlink.util.EnumValue;
import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.math.BigInteger;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;

/**
 * An in-test flight controller: a TCP server on loopback speaking real MAVLink 2 through
 * io.dronefleet, behaving as mavlink-notes §2 says ArduCopter does, with a crude kinematic
 * model so a whole flight can be flown: 1 Hz heartbeat with ArduCopter's base_mode, telemetry
 * only once requested, COMMAND_ACKs, DO_SET_MODE and SET_MODE, arm, take-off, AUTO through the
 * uploaded mission (MISSION_ITEM_REACHED for each item), GUIDED position targets, LAND with a
 * disarm on the ground, and the mission protocol both ways. Knobs let tests make it misbehave:
 * ignore mode requests, use MISSION_REQUEST_INT, refuse uploads, fall silent, drop the
 * connection, or write raw bytes between frames. Not a flight model: the virtual copter of
 * mbcap-sim is.
 */
public final class TestVehicle implements AutoCloseable {

    private static final int SYS = 1;
    private static final int COMP = 1;
    private static final double M_PER_DEG = 111_320.0;

    private final ServerSocket server;
    private final List<Object> received = new CopyOnWriteArrayList<>();
    private final Map<Integer, Long> intervalsUs = new ConcurrentHashMap<>();
    private final Thread acceptor;
    private volatile boolean closed;
    private volatile Session session;

    // Knobs.
    private volatile int ignoreModeRequests;
    private volatile boolean requestInt;
    private volatile int uploadResult = 0;
    private volatile boolean answerMissionCount = true;
    private volatile boolean silent;
    private volatile double speed = 10;

    // State, guarded by this.
    private int customMode = 0;
    private boolean armed;
    private final double homeLat;
    private final double homeLon;
    private final double homeAlt;
    private double lat;
    private double lon;
    private double alt;
    private double vn;
    private double ve;
    private double vd;
    private double climbTo = Double.NaN;
    private double[] guided;
    private final List<MissionItemInt> mission = new ArrayList<>();
    private List<MissionItemInt> incoming;
    private int uploadCount;
    private int current = 1;
    private boolean reported;

    /** Serves on a free loopback port with home at {@code lat, lon, alt} (AMSL). */
    public TestVehicle(double lat, double lon, double alt) throws IOException {
        this(0, lat, lon, alt);
    }

    /** Serves on {@code port} (0 for any). */
    public TestVehicle(int port, double lat, double lon, double alt) throws IOException {
        this.server = new ServerSocket();
        server.setReuseAddress(true);
        server.bind(new InetSocketAddress(InetAddress.getLoopbackAddress(), port));
        this.homeLat = lat;
        this.homeLon = lon;
        this.homeAlt = alt;
        this.lat = lat;
        this.lon = lon;
        this.acceptor = new Thread(this::accept, "test-vehicle-accept");
        acceptor.setDaemon(true);
        acceptor.start();
    }

    /** Returns the port, for {@code tcp:127.0.0.1:PORT}. */
    public int port() {
        return server.getLocalPort();
    }

    /** Returns the link spec of this vehicle. */
    public String spec() {
        return "tcp:127.0.0.1:" + port();
    }

    /** Ignores the next {@code n} mode requests (DO_SET_MODE and SET_MODE). */
    public void ignoreModeRequests(int n) {
        ignoreModeRequests = n;
    }

    /** Asks for mission items with MISSION_REQUEST_INT instead of MISSION_REQUEST. */
    public void requestItemsWithInt(boolean useInt) {
        requestInt = useInt;
    }

    /** Answers a finished upload with MAV_MISSION_RESULT {@code result} (0 = accepted). */
    public void uploadResult(int result) {
        uploadResult = result;
    }

    /** Whether MISSION_COUNT is answered at all. */
    public void answerMissionCount(boolean answer) {
        answerMissionCount = answer;
    }

    /** Stops ({@code true}) or resumes every message the vehicle sends. */
    public void silent(boolean quiet) {
        silent = quiet;
    }

    /** Sets the horizontal speed in AUTO and GUIDED [m/s]. */
    public void speed(double metresPerSecond) {
        speed = metresPerSecond;
    }

    /** Closes the current connection (the server keeps listening). */
    public void dropConnection() {
        Session s = session;
        if (s != null) {
            s.close();
        }
    }

    /** Writes raw bytes to the current connection, between whole frames. */
    public void writeRaw(byte[] bytes) throws IOException {
        Session s = session;
        if (s == null) {
            throw new IOException("no connection");
        }
        s.out.writeRaw(bytes);
    }

    /** Sends {@code payload} as MAVLink 2 from the vehicle. */
    public void send(Object payload) throws IOException {
        Session s = session;
        if (s == null) {
            throw new IOException("no connection");
        }
        s.connection.send2(SYS, COMP, payload);
    }

    /** Tells whether a client is connected. */
    public boolean connected() {
        Session s = session;
        return s != null && !s.socket.isClosed();
    }

    /** Returns every message received, in order. */
    public List<Object> received() {
        return List.copyOf(received);
    }

    /** Returns the received messages of type {@code type}. */
    public <T> List<T> received(Class<T> type) {
        List<T> out = new ArrayList<>();
        for (Object o : received) {
            if (type.isInstance(o)) {
                out.add(type.cast(o));
            }
        }
        return out;
    }

    /** Returns the received COMMAND_LONGs with command {@code id}. */
    public List<CommandLong> commands(int id) {
        return received(CommandLong.class).stream().filter(c -> c.command().value() == id)
                .toList();
    }

    /** Returns the interval requested for message {@code id} [µs], or -1. */
    public long intervalUs(int id) {
        return intervalsUs.getOrDefault(id, -1L);
    }

    /** Returns the stored mission (home first). */
    public synchronized List<MissionItemInt> mission() {
        return List.copyOf(mission);
    }

    /** Returns the current mode number. */
    public synchronized int customMode() {
        return customMode;
    }

    /** Tells whether it is armed. */
    public synchronized boolean armed() {
        return armed;
    }

    /** Returns the altitude above home [m]. */
    public synchronized double altitude() {
        return alt;
    }

    /** Returns the position as lat, lon [deg]. */
    public synchronized double[] position() {
        return new double[] {lat, lon};
    }

    @Override
    public void close() {
        closed = true;
        try {
            server.close();
        } catch (IOException ignored) {
            // closing
        }
        dropConnection();
        acceptor.interrupt();
    }

    private void accept() {
        while (!closed) {
            try {
                Socket s = server.accept();
                s.setTcpNoDelay(true);
                Session old = session;
                if (old != null) {
                    old.close();
                }
                session = new Session(s);
                session.start();
            } catch (IOException e) {
                return;
            }
        }
    }

    /** One client connection: a reader and a 20 Hz simulation-and-telemetry loop. */
    private final class Session {
        final Socket socket;
        final LockedOutput out;
        final MavlinkConnection connection;
        final Map<Integer, Long> lastSent = new ConcurrentHashMap<>();

        Session(Socket socket) throws IOException {
            this.socket = socket;
            this.out = new LockedOutput(socket.getOutputStream());
            this.connection = MavlinkConnection.create(
                    new BufferedInputStream(socket.getInputStream()), out);
        }

        void start() {
            Thread r = new Thread(this::read, "test-vehicle-read");
            Thread w = new Thread(this::run, "test-vehicle-run");
            r.setDaemon(true);
            w.setDaemon(true);
            r.start();
            w.start();
        }

        void close() {
            try {
                socket.close();
            } catch (IOException ignored) {
                // closing
            }
        }

        private void read() {
            try {
                while (!socket.isClosed()) {
                    MavlinkMessage<?> m = connection.next();
                    received.add(m.getPayload());
                    handle(m.getPayload());
                }
            } catch (IOException e) {
                close();
            }
        }

        private void run() {
            long lastHeartbeat = 0;
            long last = System.nanoTime();
            while (!socket.isClosed()) {
                long now = System.nanoTime();
                double dt = (now - last) / 1e9;
                last = now;
                step(dt);
                try {
                    if (!silent) {
                        if (now - lastHeartbeat >= 1_000_000_000L) {
                            lastHeartbeat = now;
                            send2(heartbeat());
                        }
                        stream(now, 33, TestVehicle.this::positionMessage);
                        stream(now, 24, TestVehicle.this::gps);
                        stream(now, 1, () -> SysStatus.builder().batteryRemaining(87).build());
                        stream(now, 42, TestVehicle.this::missionCurrent);
                        stream(now, 242, TestVehicle.this::home);
                        for (Object o : takeReports()) {
                            send2(o);
                        }
                    }
                    TimeUnit.MILLISECONDS.sleep(50);
                } catch (IOException | InterruptedException e) {
                    close();
                    return;
                }
            }
        }

        private void stream(long now, int id, java.util.function.Supplier<Object> message)
                throws IOException {
            long us = intervalsUs.getOrDefault(id, -1L);
            if (us <= 0) {
                return;
            }
            long prev = lastSent.getOrDefault(id, 0L);
            if (now - prev >= us * 1000) {
                lastSent.put(id, now);
                send2(message.get());
            }
        }

        void send2(Object payload) throws IOException {
            if (!silent) {
                connection.send2(SYS, COMP, payload);
            }
        }
    }

    private synchronized Heartbeat heartbeat() {
        int base = 1 | 16 | 64 | (customMode == 0 ? 0 : 8) | (armed ? 128 : 0);
        return Heartbeat.builder().type(MavType.MAV_TYPE_QUADROTOR)
                .autopilot(MavAutopilot.MAV_AUTOPILOT_ARDUPILOTMEGA)
                .baseMode(EnumValue.create(base)).customMode(customMode)
                .systemStatus(armed ? MavState.MAV_STATE_ACTIVE : MavState.MAV_STATE_STANDBY)
                .mavlinkVersion(3).build();
    }

    private synchronized Object positionMessage() {
        double hdg = Math.toDegrees(Math.atan2(ve, vn));
        return GlobalPositionInt.builder().timeBootMs(System.nanoTime() / 1_000_000)
                .lat((int) Math.round(lat * 1e7)).lon((int) Math.round(lon * 1e7))
                .alt((int) Math.round((homeAlt + alt) * 1000))
                .relativeAlt((int) Math.round(alt * 1000))
                .vx((int) Math.round(vn * 100)).vy((int) Math.round(ve * 100))
                .vz((int) Math.round(vd * 100))
                .hdg((int) Math.round(((hdg + 360) % 360) * 100)).build();
    }

    private synchronized Object gps() {
        return GpsRawInt.builder().timeUsec(BigInteger.ZERO)
                .fixType(GpsFixType.GPS_FIX_TYPE_3D_FIX).lat((int) Math.round(lat * 1e7))
                .lon((int) Math.round(lon * 1e7)).satellitesVisible(12).build();
    }

    private Object home() {
        return HomePosition.builder().latitude((int) Math.round(homeLat * 1e7))
                .longitude((int) Math.round(homeLon * 1e7))
                .altitude((int) Math.round(homeAlt * 1000)).q(List.of(1f, 0f, 0f, 0f)).build();
    }

    private synchronized Object missionCurrent() {
        return MissionCurrent.builder().seq(current).build();
    }

    private final List<Object> reports = new CopyOnWriteArrayList<>();

    private List<Object> takeReports() {
        List<Object> out = new ArrayList<>(reports);
        reports.removeAll(out);
        return out;
    }

    private void handle(Object p) throws IOException {
        Session s = session;
        if (s == null) {
            return;
        }
        if (p instanceof CommandLong c) {
            Object reply = command(c);
            if (reply != null) {
                s.send2(reply);
            }
        } else if (p instanceof SetMode m) {
            if (ignoreModeRequests > 0) {
                ignoreModeRequests--;
            } else {
                setMode((int) m.customMode());
            }
        } else if (p instanceof RequestDataStream r) {
            if (r.reqStreamId() == 6 && r.reqMessageRate() > 0) {
                intervalsUs.putIfAbsent(33, 1_000_000L / r.reqMessageRate());
            }
        } else if (p instanceof SetPositionTargetGlobalInt t) {
            synchronized (this) {
                if (customMode == 4 && t.typeMask().value() == 3576) {
                    guided = new double[] {t.latInt() / 1e7, t.lonInt() / 1e7, t.alt()};
                }
            }
        } else if (p instanceof MissionCount c) {
            if (!answerMissionCount) {
                return;
            }
            synchronized (this) {
                uploadCount = c.count();
                incoming = new ArrayList<>();
            }
            requestItem(s, 0);
        } else if (p instanceof MissionItemInt item) {
            onItem(s, item);
        } else if (p instanceof MissionRequestList) {
            s.send2(MissionCount.builder().targetSystem(255).targetComponent(190)
                    .count(mission().size()).missionType(MavMissionType.MAV_MISSION_TYPE_MISSION)
                    .build());
        } else if (p instanceof MissionRequestInt r) {
            List<MissionItemInt> m = mission();
            if (r.seq() < m.size()) {
                s.send2(m.get(r.seq()));
            }
        } else if (p instanceof MissionAck) {
            return;  // the end of a download
        }
    }

    private void onItem(Session s, MissionItemInt item) throws IOException {
        boolean last;
        synchronized (this) {
            if (incoming == null || item.seq() != incoming.size()) {
                return;
            }
            incoming.add(item);
            last = incoming.size() == uploadCount;
            if (last && uploadResult == 0) {
                mission.clear();
                mission.addAll(incoming);
                current = 1;
            }
            if (last) {
                incoming = null;
            }
        }
        if (last) {
            s.send2(MissionAck.builder().targetSystem(255).targetComponent(190)
                    .type(EnumValue.create(MavMissionResult.class, uploadResult))
                    .missionType(MavMissionType.MAV_MISSION_TYPE_MISSION).build());
        } else {
            requestItem(s, item.seq() + 1);
        }
    }

    private void requestItem(Session s, int seq) throws IOException {
        if (requestInt) {
            s.send2(MissionRequestInt.builder().targetSystem(255).targetComponent(190).seq(seq)
                    .missionType(MavMissionType.MAV_MISSION_TYPE_MISSION).build());
        } else {
            s.send2(MissionRequest.builder().targetSystem(255).targetComponent(190).seq(seq)
                    .missionType(MavMissionType.MAV_MISSION_TYPE_MISSION).build());
        }
    }

    private synchronized Object command(CommandLong c) {
        int id = c.command().value();
        MavResult result = MavResult.MAV_RESULT_ACCEPTED;
        switch (id) {
            case 511 -> intervalsUs.put((int) c.param1(), (long) c.param2());
            case 410, 512 -> reports.add(home());
            case 176 -> {
                if (ignoreModeRequests > 0) {
                    ignoreModeRequests--;
                    return null;
                }
                setMode((int) c.param2());
            }
            case 400 -> armed = c.param1() == 1;
            case 22 -> {
                if (!armed || customMode != 4 || alt > 0.5) {
                    result = MavResult.MAV_RESULT_FAILED;
                } else {
                    climbTo = c.param7();
                }
            }
            case 300 -> {
                if (armed) {
                    customMode = 3;
                } else {
                    result = MavResult.MAV_RESULT_FAILED;
                }
            }
            case 178 -> {
                if (c.param2() > 0) {
                    speed = c.param2();
                } else {
                    result = MavResult.MAV_RESULT_DENIED;
                }
            }
            default -> result = MavResult.MAV_RESULT_UNSUPPORTED;
        }
        return CommandAck.builder().command(EnumValue.create(MavCmd.class, id)).result(result)
                .targetSystem(255).targetComponent(190).build();
    }

    private synchronized void setMode(int mode) {
        customMode = mode;
        if (mode != 4) {
            guided = null;
        }
    }

    /** Moves the vehicle by {@code dt} seconds: climb, AUTO legs, GUIDED, LAND. */
    private synchronized void step(double dt) {
        vn = 0;
        ve = 0;
        vd = 0;
        if (!armed) {
            return;
        }
        if (!Double.isNaN(climbTo)) {
            climb(climbTo, dt);
            if (Math.abs(alt - climbTo) < 0.05) {
                climbTo = Double.NaN;
            }
        }
        if (customMode == 4 && guided != null) {
            flyTo(guided[0], guided[1], guided[2], dt);
        } else if (customMode == 3) {
            auto(dt);
        } else if (customMode == 9) {
            land(dt);
        }
    }

    private void auto(double dt) {
        if (current >= mission.size()) {
            return;  // loiter at the end, as ArduCopter does
        }
        MissionItemInt item = mission.get(current);
        int cmd = item.command().value();
        boolean done;
        if (cmd == 22) {
            climb(item.z(), dt);
            done = Math.abs(alt - item.z()) < 0.2;
        } else if (cmd == 21) {
            land(dt);
            done = false;
        } else {
            done = flyTo(item.x() / 1e7, item.y() / 1e7, item.z(), dt);
        }
        if (done) {
            reports.add(MissionItemReached.builder().seq(current).build());
            current++;
        }
    }

    private void land(double dt) {
        climb(0, dt);
        if (alt <= 0.01) {
            alt = 0;
            armed = false;  // landed: ArduCopter disarms
        }
    }

    private void climb(double target, double dt) {
        double step = Math.min(Math.abs(target - alt), 3 * dt);
        double dir = Math.signum(target - alt);
        alt += dir * step;
        vd = -dir * (step / Math.max(dt, 1e-3));
    }

    private boolean flyTo(double tLat, double tLon, double tAlt, double dt) {
        double dn = (tLat - lat) * M_PER_DEG;
        double de = (tLon - lon) * M_PER_DEG * Math.cos(Math.toRadians(lat));
        double d = Math.hypot(dn, de);
        double step = Math.min(d, speed * dt);
        if (d > 1e-6) {
            lat += dn / d * step / M_PER_DEG;
            lon += de / d * step / (M_PER_DEG * Math.cos(Math.toRadians(lat)));
            vn = dn / d * speed;
            ve = de / d * speed;
        }
        climb(tAlt, dt);
        return d - step < 0.5 && Math.abs(alt - tAlt) < 0.5;
    }

    /** Polls {@code condition} every 20 ms until true or {@code seconds} pass. */
    public static boolean await(double seconds, java.util.function.BooleanSupplier condition)
            throws InterruptedException {
        long deadline = System.nanoTime() + (long) (seconds * 1e9);
        while (System.nanoTime() < deadline) {
            if (condition.getAsBoolean()) {
                return true;
            }
            Thread.sleep(20);
        }
        return condition.getAsBoolean();
    }

    /** Returns the received messages matching {@code test}. */
    public List<Object> received(Predicate<Object> test) {
        return received.stream().filter(test).toList();
    }

    /** An output stream whose writes and raw injections do not interleave inside a frame. */
    private static final class LockedOutput extends OutputStream {
        private final OutputStream out;

        LockedOutput(OutputStream out) {
            this.out = out;
        }

        @Override
        public synchronized void write(int b) throws IOException {
            out.write(b);
        }

        @Override
        public synchronized void write(byte[] b, int off, int len) throws IOException {
            out.write(b, off, len);
        }

        @Override
        public synchronized void flush() throws IOException {
            out.flush();
        }

        synchronized void writeRaw(byte[] bytes) throws IOException {
            out.write(bytes);
            out.flush();
        }
    }
}
