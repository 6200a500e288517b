package org.mbcap.uav.mavlink;

import io.dronefleet.mavlink.MavlinkConnection;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.util.List;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;

/**
 * One MAVLink link to the flight controller, kept open: a reader thread decodes messages and
 * hands them to a {@link Handler}; a writer thread sends queued messages as MAVLink 2 (only
 * {@code send2}, mavlink-notes §1.6). When the transport fails or ends, or {@link #reopen} is
 * called, it is closed and opened again after a back-off that doubles from 0.25 s to 4 s and
 * starts over once a connection has carried a message.
 *
 * <p>{@link #send} never blocks: it queues the message while a transport is open and says
 * false otherwise. The queue is cleared on every disconnect, so no stale command fires when a
 * link returns. Thread-safe.
 */
public final class MavlinkLink implements AutoCloseable {

    /** Receives what the link sees; called on the reader thread, must not block for long. */
    public interface Handler {
        /** A decoded message. */
        void onMessage(InboundMessage message);

        /** The transport is open ({@code description} says which). */
        default void onConnected(String description) {
        }

        /** The transport closed, or could not be opened, for {@code reason}. */
        default void onDisconnected(String reason) {
        }
    }

    /**
     * Sees every frame on the link, whole, as it went: for a telemetry log ({@link Tlog}) and
     * for ground stations (issue 22). Called on the link's reader or writer thread; must not
     * block; what it throws is counted and ignored.
     */
    public interface FrameTap {
        /** A frame from the flight controller that decoded as {@code message}. */
        void fromVehicle(byte[] frame, InboundMessage message);

        /** A frame this link sent to the flight controller. */
        void toVehicle(byte[] frame, int offset, int length);
    }

    private static final System.Logger LOG = System.getLogger(MavlinkLink.class.getName());
    private static final long FIRST_BACKOFF_MS = 250;
    private static final long MAX_BACKOFF_MS = 4000;
    private static final int QUEUE = 256;

    private final LinkSpec spec;
    private final int systemId;
    private final int componentId;
    private final Handler handler;
    private final LinkCounters counters = new LinkCounters();
    private final BlockingQueue<Object> outbox = new ArrayBlockingQueue<>(QUEUE);
    private final List<FrameTap> taps = new CopyOnWriteArrayList<>();
    private final Object transportLock = new Object();
    private Transport transport;
    private MavlinkConnection writer;
    private Thread readerThread;
    private Thread writerThread;
    private volatile boolean closed;
    private volatile String lastError = "";
    private volatile String reopenReason;

    /**
     * Prepares the link; {@link #start()} opens it.
     *
     * @param systemId the system id our messages carry (the GCS id, mavlink-notes §2.8)
     * @param componentId the component id our messages carry
     */
    public MavlinkLink(LinkSpec spec, int systemId, int componentId, Handler handler) {
        this.spec = spec;
        this.systemId = systemId;
        this.componentId = componentId;
        this.handler = handler;
    }

    /** Starts the reader and writer threads; the first open is attempted at once. */
    public synchronized void start() {
        if (readerThread != null) {
            throw new IllegalStateException("already started");
        }
        readerThread = new Thread(this::readLoop, "mavlink-reader");
        writerThread = new Thread(this::writeLoop, "mavlink-writer");
        readerThread.setDaemon(true);
        writerThread.setDaemon(true);
        readerThread.start();
        writerThread.start();
    }

    /** Adds {@code tap}, which sees every frame from now on. */
    public void addFrameTap(FrameTap tap) {
        taps.add(tap);
    }

    /** Returns the link's spec. */
    public LinkSpec spec() {
        return spec;
    }

    /**
     * Queues {@code payload} (an io.dronefleet message) for sending; returns false when no
     * transport is open or the queue is full.
     */
    public boolean send(Object payload) {
        synchronized (transportLock) {
            if (transport == null || closed) {
                counters.sendErrors.incrementAndGet();
                return false;
            }
        }
        if (!outbox.offer(payload)) {
            counters.sendErrors.incrementAndGet();
            return false;
        }
        return true;
    }

    /** Tells whether a transport is open. */
    public boolean connected() {
        synchronized (transportLock) {
            return transport != null;
        }
    }

    /** Closes the open transport, if any, so that it is opened again after the back-off. */
    public void reopen(String reason) {
        Transport t;
        synchronized (transportLock) {
            t = transport;
        }
        if (t != null) {
            LOG.log(System.Logger.Level.INFO, "reopening " + spec.text() + ": " + reason);
            reopenReason = reason;
            t.close();
        }
    }

    /** Returns the counters. */
    public LinkStats stats() {
        return counters.snapshot();
    }

    /** Returns why the transport last closed or failed to open, or "" if it never did. */
    public String lastError() {
        return lastError;
    }

    /** Closes the transport and stops both threads. */
    @Override
    public void close() {
        closed = true;
        Transport t;
        synchronized (transportLock) {
            t = transport;
        }
        if (t != null) {
            t.close();
        }
        Thread r;
        Thread w;
        synchronized (this) {
            r = readerThread;
            w = writerThread;
        }
        for (Thread thread : new Thread[] {r, w}) {
            if (thread != null) {
                thread.interrupt();
                try {
                    thread.join(TimeUnit.SECONDS.toMillis(3));
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        }
    }

    private void readLoop() {
        long backoff = FIRST_BACKOFF_MS;
        while (!closed) {
            Transport t;
            try {
                t = Transports.open(spec);
            } catch (IOException | RuntimeException e) {
                lastError = describe(e);
                handler.onDisconnected(lastError);
                if (!pause(backoff)) {
                    return;
                }
                backoff = Math.min(2 * backoff, MAX_BACKOFF_MS);
                continue;
            }
            synchronized (transportLock) {
                if (closed) {
                    t.close();
                    return;
                }
                transport = t;
                writer = MavlinkConnection.builder(InputStream.nullInputStream(),
                        tapped(t.output())).build();
            }
            counters.connects.incrementAndGet();
            handler.onConnected(t.describe());
            boolean heard = false;
            String reason;
            try {
                FrameDecoder decoder = new FrameDecoder(t.input(), counters);
                while (!closed) {
                    InboundMessage m = decoder.next();
                    heard = true;
                    tap(decoder.lastFrame(), m);
                    dispatch(m);
                }
                reason = "closed";
            } catch (IOException | RuntimeException e) {
                reason = describe(e);
            }
            synchronized (transportLock) {
                transport = null;
                writer = null;
                outbox.clear();
            }
            t.close();
            if (closed) {
                return;
            }
            counters.disconnects.incrementAndGet();
            String why = reopenReason;
            reopenReason = null;
            lastError = why != null ? why : reason;
            handler.onDisconnected(lastError);
            if (heard) {
                backoff = FIRST_BACKOFF_MS;
            }
            if (!pause(backoff)) {
                return;
            }
            backoff = Math.min(2 * backoff, MAX_BACKOFF_MS);
        }
    }

    private void dispatch(InboundMessage m) {
        try {
            handler.onMessage(m);
        } catch (RuntimeException e) {
            counters.handlerErrors.incrementAndGet();
            LOG.log(System.Logger.Level.WARNING, "handling " + m.payload().getClass()
                    .getSimpleName() + " failed", e);
        }
    }

    private void tap(byte[] frame, InboundMessage m) {
        for (FrameTap t : taps) {
            try {
                t.fromVehicle(frame, m);
            } catch (RuntimeException e) {
                counters.handlerErrors.incrementAndGet();
            }
        }
    }

    /** The transport's output, each frame also shown to the taps (one frame per write). */
    private OutputStream tapped(OutputStream out) {
        return new OutputStream() {
            @Override
            public void write(int b) throws IOException {
                write(new byte[] {(byte) b}, 0, 1);
            }

            @Override
            public void write(byte[] b, int off, int len) throws IOException {
                out.write(b, off, len);
                for (FrameTap t : taps) {
                    try {
                        t.toVehicle(b, off, len);
                    } catch (RuntimeException e) {
                        counters.handlerErrors.incrementAndGet();
                    }
                }
            }

            @Override
            public void flush() throws IOException {
                out.flush();
            }

            @Override
            public void close() throws IOException {
                out.close();
            }
        };
    }

    private void writeLoop() {
        while (!closed) {
            Object payload;
            try {
                payload = outbox.take();
            } catch (InterruptedException e) {
                return;
            }
            MavlinkConnection w;
            Transport t;
            synchronized (transportLock) {
                w = writer;
                t = transport;
            }
            if (w == null) {
                counters.sendErrors.incrementAndGet();
                continue;
            }
            try {
                w.send2(systemId, componentId, payload);
                counters.messagesSent.incrementAndGet();
            } catch (IOException | RuntimeException e) {
                counters.sendErrors.incrementAndGet();
                lastError = "write failed: " + e.getMessage();
                t.close();  // the reader notices and reconnects
            }
        }
    }

    private static String describe(Exception e) {
        return e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
    }

    private boolean pause(long millis) {
        try {
            Thread.sleep(millis);
            return !closed;
        } catch (InterruptedException e) {
            return false;
        }
    }
}
