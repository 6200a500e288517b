package org.mbcap.sim.sitl;

import java.util.Locale;
import java.util.concurrent.atomic.AtomicLong;

/**
 * What one link received and dropped, kept while it runs: every byte that reached the session,
 * the bytes of valid frames among them, and the rest (garbage, truncated frames, messages of an
 * unknown id or a bad CRC) skipped and counted, never fatal. Thread-safe.
 */
public final class LinkStats {

    private final AtomicLong bytesIn = new AtomicLong();
    private final AtomicLong frames = new AtomicLong();
    private final AtomicLong frameBytes = new AtomicLong();
    private final AtomicLong unhandled = new AtomicLong();
    private final AtomicLong notForUs = new AtomicLong();
    private final AtomicLong failed = new AtomicLong();
    private final AtomicLong dropped = new AtomicLong();
    private final AtomicLong sent = new AtomicLong();

    void countBytes(long n) {
        bytesIn.addAndGet(n);
    }

    void countFrame(int length) {
        frames.incrementAndGet();
        frameBytes.addAndGet(length);
    }

    void countUnhandled() {
        unhandled.incrementAndGet();
    }

    void countNotForUs() {
        notForUs.incrementAndGet();
    }

    void countFailed() {
        failed.incrementAndGet();
    }

    void countDropped() {
        dropped.incrementAndGet();
    }

    void countSent() {
        sent.incrementAndGet();
    }

    /** Returns the bytes received. */
    public long bytesIn() {
        return bytesIn.get();
    }

    /** Returns the valid MAVLink frames received. */
    public long frames() {
        return frames.get();
    }

    /**
     * Returns the bytes that were not part of a valid frame: garbage, truncated frames, unknown
     * message ids, bad CRCs. Between messages this is exact; while a frame is still arriving
     * its bytes count here until it is complete.
     */
    public long skippedBytes() {
        return bytesIn.get() - frameBytes.get();
    }

    /** Returns the valid messages the vehicle does not handle (FTP, RC override, ...). */
    public long unhandled() {
        return unhandled.get();
    }

    /** Returns the messages addressed to another system or component. */
    public long notForUs() {
        return notForUs.get();
    }

    /** Returns the messages whose handling failed (a bug; each is logged). */
    public long failed() {
        return failed.get();
    }

    /** Returns the outgoing messages dropped because the peer did not read them. */
    public long dropped() {
        return dropped.get();
    }

    /** Returns the messages sent. */
    public long sent() {
        return sent.get();
    }

    /** Returns a one-line summary. */
    public String summary() {
        return String.format(Locale.ROOT, "%d frames in (%d bytes, %d skipped), %d unhandled, "
                + "%d for others, %d failed; %d sent, %d dropped", frames(), bytesIn(),
                skippedBytes(), unhandled(), notForUs(), failed(), sent(), dropped());
    }
}
