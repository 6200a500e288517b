package org.mbcap.log;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import java.io.Closeable;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import org.mbcap.protocol.ProtocolEvent;
import org.mbcap.protocol.ProtocolListener;

/**
 * Writes events as JSON lines ({@code events.jsonl}): one object per line with the time in
 * seconds since the run's origin ({@code t}), the UAV ({@code uav}), the kind ({@code event})
 * and its fields. Protocol events arrive as a {@link ProtocolListener}; the simulator and the
 * deployment jar add their own through {@link #record}.
 *
 * <p>With {@link Flush#EVERY_LINE} each line reaches the operating system before the call
 * returns, so a killed process or a power cut loses at most the line being written; {@link
 * Flush#BUFFERED} is for fast-time runs, which flush on close. Thread-safe.
 */
public final class JsonlEventLog implements ProtocolListener, Closeable {

    /** When lines are handed to the operating system. */
    public enum Flush {
        /** After every line. */
        EVERY_LINE,
        /** When the buffer fills and on close. */
        BUFFERED
    }

    private static final JsonFactory JSON = new JsonFactory();

    private final JsonGenerator out;
    private long originNanos;
    private final Flush flush;
    private boolean closed;

    /** Writes to {@code stream}; times are counted from {@code originNanos}. */
    public JsonlEventLog(OutputStream stream, long originNanos, Flush flush) {
        try {
            this.out = JSON.createGenerator(stream);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        this.out.setRootValueSeparator(null);
        this.originNanos = originNanos;
        this.flush = flush;
    }

    /**
     * Creates (or replaces) {@code file} and writes to it. A FileOutputStream, not a channel:
     * a channel closes itself for every thread when one writer is interrupted (issue 23).
     */
    public static JsonlEventLog create(Path file, long originNanos, Flush flush)
            throws IOException {
        return new JsonlEventLog(new FileOutputStream(file.toFile()), originNanos, flush);
    }

    @Override
    public void onEvent(ProtocolEvent e) {
        if (e instanceof ProtocolEvent.StateChanged s) {
            record(s.timeNanos(), s.uavId(), "state", "from", s.from().name(), "to",
                    s.to().name(), "other", s.otherId(), "reason", s.reason());
        } else if (e instanceof ProtocolEvent.RiskDetected r) {
            record(r.timeNanos(), r.uavId(), "risk", "other", r.otherId(), "x",
                    r.location().x(), "y", r.location().y(), "z", r.location().z());
        } else if (e instanceof ProtocolEvent.CommandIssued c) {
            record(c.timeNanos(), c.uavId(), "command", "command", c.command(), "accepted",
                    c.accepted());
        }
    }

    /**
     * Writes one line: time {@code timeNanos} (on the origin's clock), UAV {@code uav}, kind
     * {@code event}, then {@code fields} as name, value pairs (String, Number or Boolean).
     */
    public synchronized void record(long timeNanos, long uav, String event, Object... fields) {
        if (closed) {
            return;
        }
        if (fields.length % 2 != 0) {
            throw new IllegalArgumentException("fields come in name, value pairs");
        }
        try {
            out.writeStartObject();
            out.writeNumberField("t", Math.round((timeNanos - originNanos) / 1e6) / 1e3);
            out.writeNumberField("uav", uav);
            out.writeStringField("event", event);
            for (int i = 0; i < fields.length; i += 2) {
                String name = (String) fields[i];
                Object v = fields[i + 1];
                if (v instanceof Integer || v instanceof Long) {
                    out.writeNumberField(name, ((Number) v).longValue());
                } else if (v instanceof Number n) {
                    out.writeNumberField(name, n.doubleValue());
                } else if (v instanceof Boolean b) {
                    out.writeBooleanField(name, b);
                } else {
                    out.writeStringField(name, String.valueOf(v));
                }
            }
            out.writeEndObject();
            out.writeRaw('\n');
            if (flush == Flush.EVERY_LINE) {
                out.flush();
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write the event log", e);
        }
    }

    /**
     * Counts later lines' times from {@code newOriginNanos}: a real-time run learns its clock's
     * origin only when it starts.
     */
    public synchronized void rebase(long newOriginNanos) {
        this.originNanos = newOriginNanos;
    }

    /** Hands every buffered line to the operating system. */
    public synchronized void flush() throws IOException {
        if (!closed) {
            out.flush();
        }
    }

    @Override
    public synchronized void close() throws IOException {
        if (!closed) {
            closed = true;
            out.close();
        }
    }
}
