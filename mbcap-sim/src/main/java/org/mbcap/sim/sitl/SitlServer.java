package org.mbcap.sim.sitl;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.net.SocketException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import org.mbcap.geo.UtmPoint;
import org.mbcap.runtime.Clock;
import org.mbcap.uav.mavlink.Tlog;

/**
 * Serves virtual copters the way ArduPilot's SITL does (mavlink-notes §2.2): copter i on TCP
 * port 5760 + 10·i, sysid i + 1, compid 1, MAVLink1 or 2 as the firmware speaks
 * ({@link FirmwareProfile}), booting from the first connection, any number of ground-station
 * connections per port, each a {@link MavlinkSession}; a client may disconnect and come back. One
 * scheduler thread steps every copter's physics on the {@link VehicleClock} and queues each
 * link's heartbeat and telemetry, so no slow client can stall the copters (each link writes on
 * its own thread and drops what it cannot send).
 */
public final class SitlServer implements AutoCloseable {

    private final SitlOptions options;
    private final VehicleClock clock;
    private final GeoFrame geo;
    private final List<SitlCopter> copters = new ArrayList<>();
    private final List<ServerSocket> listeners = new ArrayList<>();
    private final List<List<MavlinkSession>> sessions = new ArrayList<>();
    private final List<Thread> acceptors = new ArrayList<>();
    /** Each copter's telemetry log, or none. */
    private final List<Tlog> tlogs = new ArrayList<>();
    private final ScheduledExecutorService scheduler;
    private volatile boolean closed;

    private SitlServer(SitlOptions options, Clock wall) {
        this.options = options;
        this.clock = new VehicleClock(wall, options.speedup());
        this.geo = new GeoFrame(options.homes().get(0));
        this.scheduler = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "sitl-scheduler");
            t.setDaemon(true);
            return t;
        });
    }

    /**
     * Binds every port, boots the copters and starts serving.
     *
     * @throws IOException if a port cannot be bound; the message names it
     */
    public static SitlServer start(SitlOptions options, Clock wall) throws IOException {
        FrameWriter.warmUp();
        SitlServer s = new SitlServer(options, wall);
        try {
            s.bind();
            s.openTlogs();
        } catch (IOException e) {
            s.close();
            throw e;
        }
        s.boot(System.currentTimeMillis() * 1000);
        return s;
    }

    private void openTlogs() throws IOException {
        if (options.tlogDir() == null) {
            return;
        }
        for (int i = 0; i < options.count(); i++) {
            Path file = options.tlogDir().resolve("copter-" + (i + 1) + ".tlog");
            try {
                tlogs.add(Tlog.open(file, options.log()));
            } catch (IOException e) {
                throw new IOException("cannot write the telemetry log " + file + ": "
                        + e.getMessage(), e);
            }
        }
    }

    /** Returns copter {@code i}'s telemetry log file, if the options asked for one. */
    public Optional<Path> tlog(int i) {
        return i < tlogs.size() ? Optional.of(tlogs.get(i).file()) : Optional.empty();
    }

    private void bind() throws IOException {
        for (int i = 0; i < options.count(); i++) {
            ServerSocket ss = new ServerSocket();
            ss.setReuseAddress(true);
            try {
                ss.bind(new InetSocketAddress(options.bind(), options.portOf(i)));
            } catch (IOException e) {
                ss.close();
                throw new IOException("cannot listen on " + options.bind().getHostAddress() + ":"
                        + options.portOf(i) + " for copter " + (i + 1) + ": " + e.getMessage()
                        + " (is another SITL running? try --base-port)", e);
            }
            listeners.add(ss);
        }
    }

    private void boot(long unixMicros) {
        long now = clock.nanoTime();
        for (int i = 0; i < options.count(); i++) {
            SitlCopter c = new SitlCopter(i + 1, homeOf(i), geo, now, unixMicros,
                    options.firmware(), options.bootTimeline(), options.unarmable().contains(i));
            copters.add(c);
            sessions.add(new CopyOnWriteArrayList<>());
            int index = i;
            Thread t = new Thread(() -> accept(index), "sitl-" + (i + 1) + "-accept");
            t.setDaemon(true);
            acceptors.add(t);
            t.start();
        }
        long tickMicros = Math.max(1000, Math.min(10_000,
                Math.round(10_000 / options.speedup())));
        scheduler.scheduleAtFixedRate(this::tick, 0, tickMicros, TimeUnit.MICROSECONDS);
    }

    private HomeLocation homeOf(int i) {
        if (options.homes().size() > 1) {
            return options.homes().get(i);
        }
        HomeLocation first = options.homes().get(0);
        if (i == 0 || options.spacing() == 0) {
            return first;
        }
        UtmPoint origin = geo.toPlane(first.point());
        LocalFrame frame = geo.localFrame(origin);
        UtmPoint p = frame.fromNed(new LocalFrame.Ned(0, options.spacing() * i, 0));
        return first.at(geo.toGeo(p));
    }

    private void accept(int i) {
        ServerSocket ss = listeners.get(i);
        while (!closed) {
            Socket s;
            try {
                s = ss.accept();
            } catch (SocketException e) {
                return;
            } catch (IOException e) {
                options.log().accept("sitl: copter " + (i + 1) + ": accept failed: "
                        + e.getMessage());
                continue;
            }
            try {
                List<MavlinkSession> list = sessions.get(i);
                MavlinkSession session = new MavlinkSession(s, copters.get(i), clock,
                        options.log(), list::remove, tlogs.isEmpty() ? null : tlogs.get(i));
                list.add(session);
                if (closed) {
                    session.close();
                    return;
                }
                session.start();
            } catch (IOException e) {
                options.log().accept("sitl: copter " + (i + 1) + ": cannot open a link: "
                        + e.getMessage());
                closeQuietly(s);
            }
        }
    }

    private void tick() {
        try {
            long now = clock.nanoTime();
            for (int i = 0; i < copters.size(); i++) {
                copters.get(i).advanceTo(now);
                for (MavlinkSession s : sessions.get(i)) {
                    s.tick(now);
                }
            }
        } catch (RuntimeException e) {
            // A bug must not stop the vehicles silently (a scheduled task that throws is
            // cancelled): report it in one line and carry on.
            options.log().accept("sitl: scheduler step failed: " + e);
        }
    }

    /** Returns the number of copters. */
    public int count() {
        return copters.size();
    }

    /** Returns the TCP port copter {@code i} (from 0) listens on. */
    public int port(int i) {
        return listeners.get(i).getLocalPort();
    }

    /** Returns copter {@code i} (from 0). */
    public SitlCopter copter(int i) {
        return copters.get(i);
    }

    /** Returns the open sessions of copter {@code i}. */
    public List<MavlinkSession> sessions(int i) {
        return List.copyOf(sessions.get(i));
    }

    /** Returns the vehicles' clock. */
    public VehicleClock clock() {
        return clock;
    }

    /** Returns the plane every copter lives in. */
    public GeoFrame geoFrame() {
        return geo;
    }

    /** Stops serving: closes the ports and every session and stops the scheduler. */
    @Override
    public void close() {
        closed = true;
        scheduler.shutdownNow();
        for (ServerSocket ss : listeners) {
            closeQuietly(ss);
        }
        for (List<MavlinkSession> list : sessions) {
            for (MavlinkSession s : list) {
                s.close();
            }
        }
        for (Tlog t : tlogs) {
            t.close();
        }
        for (Thread t : acceptors) {
            try {
                t.join(1000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
        }
        try {
            scheduler.awaitTermination(1, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void closeQuietly(AutoCloseable c) {
        try {
            c.close();
        } catch (Exception e) {
            options.log().accept("sitl: cannot close " + c + ": " + e.getMessage());
        }
    }
}
