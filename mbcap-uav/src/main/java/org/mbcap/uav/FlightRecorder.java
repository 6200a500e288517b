package org.mbcap.uav;

import java.io.BufferedWriter;
import java.io.Closeable;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStreamWriter;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import org.mbcap.copter.Telemetry;
import org.mbcap.log.JsonlEventLog;
import org.mbcap.protocol.ProtocolEvent;
import org.mbcap.protocol.ProtocolListener;
import org.mbcap.uav.mavlink.CopterEvent;
import org.mbcap.uav.mavlink.CopterEventRecord;

/**
 * What a deployed UAV writes to its log folder: {@code events.jsonl} (protocol events, copter
 * events and the deployment's steps, one JSON object a line) and {@code path.csv} (every
 * telemetry sample). Each line is handed to the operating system as it is written, and a
 * background thread forces both files to the storage device every second, so a power cut loses
 * at most the last second (a plain flush would leave up to half a minute in the page cache).
 * Thread-safe.
 *
 * <p>The files are plain {@link FileOutputStream}s synced through their descriptors, not
 * {@code FileChannel}s: a channel is closed for good when the thread writing to it is
 * interrupted, and the MAVLink reader thread that writes {@code path.csv} is interrupted when
 * the link closes (issue 17: "ClosedByInterruptException ... cannot write path.csv" and
 * "cannot close the logs: null" on a clean landing).
 */
public final class FlightRecorder implements ProtocolListener, Closeable {

    /** The path CSV's header. */
    public static final String PATH_HEADER = "t,x,y,z,speed,vspeed,heading_deg,mode,armed,"
            + "reached";

    private final long uavId;
    private final long originNanos;
    private final FileOutputStream eventsFile;
    private final FileOutputStream pathFile;
    private final JsonlEventLog events;
    private final Writer path;
    private final ScheduledExecutorService syncer;
    private boolean closed;

    private FlightRecorder(long uavId, long originNanos, Path dir) throws IOException {
        this.uavId = uavId;
        this.originNanos = originNanos;
        this.eventsFile = new FileOutputStream(dir.resolve("events.jsonl").toFile());
        this.pathFile = new FileOutputStream(dir.resolve("path.csv").toFile());
        this.events = new JsonlEventLog(eventsFile, originNanos,
                JsonlEventLog.Flush.EVERY_LINE);
        this.path = new BufferedWriter(new OutputStreamWriter(pathFile,
                StandardCharsets.UTF_8));
        this.path.write(PATH_HEADER + "\n");
        this.path.flush();
        this.syncer = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "log-sync");
            t.setDaemon(true);
            return t;
        });
        syncer.scheduleAtFixedRate(this::syncQuietly, 1, 1, TimeUnit.SECONDS);
    }

    /**
     * Creates {@code dir} if needed and starts {@code events.jsonl} and {@code path.csv} in it,
     * with times in seconds since {@code originNanos}.
     */
    public static FlightRecorder open(Path dir, long uavId, long originNanos)
            throws IOException {
        Files.createDirectories(dir);
        return new FlightRecorder(uavId, originNanos, dir);
    }

    /** Writes a deployment event: {@code event} with name, value {@code fields}. */
    public void record(long timeNanos, String event, Object... fields) {
        events.record(timeNanos, uavId, event, fields);
    }

    @Override
    public void onEvent(ProtocolEvent event) {
        events.onEvent(event);
    }

    /** Writes a copter event (link, mode, command, mission item, status text, reboot). */
    public void onCopterEvent(CopterEvent e) {
        CopterEventRecord.write(e, this::record);
    }

    /** Writes one line of {@code path.csv}. */
    public synchronized void onTelemetry(Telemetry t) {
        if (closed) {
            return;
        }
        try {
            path.write(String.format(Locale.ROOT, "%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.1f,%s,%b,%d%n",
                    (t.timeNanos() - originNanos) / 1e9, t.position().x(), t.position().y(),
                    t.position().z(), t.groundSpeed(), t.verticalSpeed(),
                    Math.toDegrees(t.heading()), t.mode().name(), t.armed(),
                    t.lastReachedSeq()));
            path.flush();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write path.csv", e);
        }
    }

    /** Forces both files to the storage device. */
    public void sync() throws IOException {
        synchronized (this) {
            if (closed) {
                return;
            }
            path.flush();
        }
        events.flush();
        synchronized (this) {
            if (closed) {
                return;
            }
            eventsFile.getFD().sync();
            pathFile.getFD().sync();
        }
    }

    /** Syncs and closes both files. */
    @Override
    public void close() throws IOException {
        syncer.shutdownNow();
        sync();
        synchronized (this) {
            if (closed) {
                return;
            }
            closed = true;
            path.close();
        }
        events.close();
        eventsFile.close();
    }

    private void syncQuietly() {
        try {
            sync();
        } catch (IOException | RuntimeException e) {
            // The next second tries again; the lines are with the operating system already.
        }
    }
}
