package org.mbcap.control;

import java.time.InstantSource;
import java.util.EnumMap;
import java.util.EnumSet;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.AtomicLongArray;

/**
 * The receiving side of the control protocol: decodes each datagram, checks its signature,
 * freshness and counter, and hands on the messages of the kinds this side handles. Every drop
 * is counted by reason and logged (the first of each reason at once, then at most one summary
 * line per reason every {@link #LOG_INTERVAL_MILLIS}); nothing a datagram holds can make it
 * throw. Thread-safe.
 */
public final class ControlInbox {

    /** Shortest interval between two log lines about one drop reason [ms]. */
    public static final long LOG_INTERVAL_MILLIS = 10_000;

    private static final System.Logger LOG = System.getLogger(ControlInbox.class.getName());

    private final String owner;
    private final ControlCodec codec;
    private final Set<MessageType> wanted;
    private final InstantSource wall;
    private final ReplayGuard guard;
    private final AtomicLong accepted = new AtomicLong();
    private final AtomicLong ignored = new AtomicLong();
    private final AtomicLongArray dropped = new AtomicLongArray(DropReason.values().length);
    private final long[] loggedAt = new long[DropReason.values().length];
    private final long[] loggedCount = new long[DropReason.values().length];

    /**
     * Creates an inbox for {@code owner} (named in the log), accepting the message kinds in
     * {@code wanted}, checked by {@code codec} and on the wall clock {@code wall}.
     */
    public ControlInbox(String owner, ControlCodec codec, Set<MessageType> wanted,
            InstantSource wall) {
        this.owner = owner;
        this.codec = codec;
        this.wanted = EnumSet.copyOf(wanted);
        this.wall = wall;
        this.guard = new ReplayGuard(codec.security().window(), ReplayGuard.DEFAULT_MAX_SENDERS);
    }

    /** Returns the message in the datagram if it passes every check, else empty (counted). */
    public Optional<Envelope> accept(byte[] data, int offset, int length) {
        Optional<MessageType> peek = ControlCodec.peekType(data, offset, length);
        if (peek.isPresent() && !wanted.contains(peek.get())) {
            ignored.incrementAndGet();
            return Optional.empty();
        }
        ControlDecode d = codec.decode(data, offset, length);
        if (d instanceof ControlDecode.Rejected r) {
            drop(r);
            return Optional.empty();
        }
        Envelope e = ((ControlDecode.Decoded) d).envelope();
        Optional<ControlDecode.Rejected> stale = guard.check(e.senderId(), e.counter(),
                e.sentAtMillis(), wall.millis());
        if (stale.isPresent()) {
            drop(stale.get());
            return Optional.empty();
        }
        accepted.incrementAndGet();
        return Optional.of(e);
    }

    /** Returns the last counter accepted from each sender, to save across a restart. */
    public Map<Long, Long> replaySnapshot() {
        return guard.snapshot();
    }

    /**
     * Remembers the counters a {@link #replaySnapshot()} of an earlier run gave, so that a
     * message accepted then is a replay now (issue 23, attack 6).
     */
    public void restoreReplayState(Map<Long, Long> counters) {
        guard.restore(counters, wall.millis());
    }

    /** Returns the counters. */
    public InboxStats stats() {
        Map<DropReason, Long> byReason = new EnumMap<>(DropReason.class);
        for (DropReason r : DropReason.values()) {
            byReason.put(r, dropped.get(r.ordinal()));
        }
        return new InboxStats(accepted.get(), ignored.get(), byReason);
    }

    private void drop(ControlDecode.Rejected r) {
        int i = r.reason().ordinal();
        long total = dropped.incrementAndGet(i);
        long now = wall.millis();
        synchronized (loggedAt) {
            if (loggedCount[i] == 0 || now - loggedAt[i] >= LOG_INTERVAL_MILLIS) {
                long since = total - loggedCount[i];
                LOG.log(System.Logger.Level.WARNING, owner + ": dropped a control message, "
                        + r.reason() + ": " + r.detail() + (since > 1 ? " (" + since
                                + " dropped for this reason since the last report)" : ""));
                loggedAt[i] = now;
                loggedCount[i] = total;
            }
        }
    }
}
