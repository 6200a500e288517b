package org.mbcap.uav;

import java.io.ByteArrayOutputStream;
import java.io.Closeable;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Locale;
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
 *
 * <p>Writing never throws and never stops the caller (issue 23, attack 3: the logger's
 * exception kept telemetry from the protocol): a file that cannot be written is reported once
 * to {@link LogHealth}, and retried ({@link LogFile}). Thread-safe.
 */
public final class FlightRecorder implements ProtocolListener, Closeable {

    /** The path CSV's header. */
    public static final String PATH_HEADER = "t,x,y,z,speed,vspeed,heading_deg,mode,armed,"
            + "reached";

    private final long uavId;
    private final long originNanos;
    private final LogFile eventsFile;
    private final LogFile pathFile;
    private final JsonlEventLog events;
    private final Thread syncer;
    private volatile boolean closed;

    private FlightRecorder(long uavId, long originNanos, Path dir, LogHealth health,
            long retryNanos) {
        this.uavId = uavId;
        this.originNanos = originNanos;
        this.eventsFile = LogFile.create(dir.resolve("events.jsonl"), new byte[0], health,
                retryNanos);
        this.pathFile = LogFile.create(dir.resolve("path.csv"), (PATH_HEADER + "\n")
                .getBytes(StandardCharsets.UTF_8), health, retryNanos);
        this.events = new JsonlEventLog(new LineStream(eventsFile), originNanos,
                JsonlEventLog.Flush.EVERY_LINE);
        // A plain thread, not an executor: an executor's task swallows an Error and stops.
        this.syncer = new Thread(this::syncEverySecond, "log-sync");
        syncer.setDaemon(true);
        syncer.start();
    }

    /**
     * Starts {@code events.jsonl} and {@code path.csv} in {@code dir} (created if needed),
     * with times in seconds since {@code originNanos}; failures go to {@code health}.
     */
    static FlightRecorder open(Path dir, long uavId, long originNanos,
            LogHealth health) {
        return open(dir, uavId, originNanos, health,
                TimeUnit.SECONDS.toNanos(LogFile.RETRY_SECONDS));
    }

    /** As above, retrying a failed file every {@code retryNanos} (tests wait less). */
    static FlightRecorder open(Path dir, long uavId, long originNanos, LogHealth health,
            long retryNanos) {
        return new FlightRecorder(uavId, originNanos, dir, health, retryNanos);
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
    public void onTelemetry(Telemetry t) {
        pathFile.append(String.format(Locale.ROOT,
                "%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.1f,%s,%b,%d%n",
                (t.timeNanos() - originNanos) / 1e9, t.position().x(), t.position().y(),
                t.position().z(), t.groundSpeed(), t.verticalSpeed(),
                Math.toDegrees(t.heading()), t.mode().name(), t.armed(),
                t.lastReachedSeq()).getBytes(StandardCharsets.UTF_8));
    }

    /** Forces both files to the storage device (or retries a failed one). */
    public void sync() {
        eventsFile.sync();
        pathFile.sync();
    }

    /** Returns the lines lost to write failures, both files together. */
    public long lostLines() {
        return eventsFile.lost() + pathFile.lost();
    }

    /** Syncs and closes both files; never throws. */
    @Override
    public void close() {
        if (closed) {
            return;
        }
        closed = true;
        syncer.interrupt();
        try {
            events.close();
        } catch (IOException e) {
            // Its stream never throws: the file reports its own failures.
        }
        eventsFile.close();
        pathFile.close();
    }

    private void syncEverySecond() {
        while (!closed) {
            try {
                TimeUnit.SECONDS.sleep(1);
            } catch (InterruptedException e) {
                return;
            }
            sync();
        }
    }

    /**
     * The event log's stream: collects the bytes of a line and hands them to the file on
     * flush (the event log flushes after every line), so a line goes out whole or not at all.
     */
    private static final class LineStream extends OutputStream {
        private final LogFile file;
        private final ByteArrayOutputStream line = new ByteArrayOutputStream(256);

        LineStream(LogFile file) {
            this.file = file;
        }

        @Override
        public synchronized void write(int b) {
            line.write(b);
        }

        @Override
        public synchronized void write(byte[] b, int off, int len) {
            line.write(b, off, len);
        }

        @Override
        public synchronized void flush() {
            if (line.size() > 0) {
                file.append(line.toByteArray());
                line.reset();
            }
        }

        @Override
        public void close() {
            flush();
        }
    }
}
