package org.mbcap.runtime;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.util.EnumMap;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.atomic.AtomicLongArray;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.BeaconTable;
import org.mbcap.beacon.BeaconVerifier;
import org.mbcap.beacon.DecodeResult;
import org.mbcap.beacon.HeardBeacon;
import org.mbcap.beacon.RejectReason;

/**
 * The Listener task (paper §4.1; reference §2.3): decodes every datagram, drops and counts
 * the malformed ones by reason, and keeps the newest beacon per sender in the {@link
 * BeaconTable}. Every {@code purgePeriod} it forgets expired beacons. It never throws for any
 * datagram content, and nothing it keeps grows with what datagrams say: the counts are a fixed
 * table by reason, the beacon table and the verifier are bounded, and refusals are reported
 * ({@link #reportTo}) at most once per reason every {@link #REJECTION_REPORT_NANOS}.
 *
 * <p>One thread calls {@link #onDatagram}; {@link #stats()} may be read from any.
 */
public final class Listener {

    /** How often expired beacons are purged (reference §1.2: 2 s). */
    public static final long PURGE_PERIOD_NANOS = 2_000_000_000L;
    /** Shortest interval between two reports of one rejection reason [ns]. */
    public static final long REJECTION_REPORT_NANOS = 10_000_000_000L;

    /** What the Listener did with the datagrams it got. */
    public record Stats(long datagrams, long stored, long own, long empty, long outdated,
            Map<RejectReason, Long> rejected) {

        /** Returns the datagrams dropped as malformed, all reasons together. */
        public long rejectedTotal() {
            return rejected.values().stream().mapToLong(Long::longValue).sum();
        }
    }

    private static final VarHandle DATAGRAMS = counter("datagrams");
    private static final VarHandle STORED = counter("stored");
    private static final VarHandle OWN = counter("own");
    private static final VarHandle EMPTY = counter("empty");
    private static final VarHandle OUTDATED = counter("outdated");

    private final BeaconCodec codec;
    private final BeaconTable table;
    private final BeaconVerifier verifier;
    // One writer (the listener thread): plain fields next to the table reference, rather
    // than an atomic array elsewhere in memory, keep a delivery to one cache line here. They
    // are written with release stores and read with acquire loads: a thread reading stats()
    // sees current counts in order, without the full fence that a volatile store costs on
    // x86 at every datagram (it also waits for the table's store of the beacon to drain).
    private long datagrams;
    private long stored;
    private long own;
    private long empty;
    private long outdated;
    private final AtomicLongArray rejected = new AtomicLongArray(RejectReason.values().length);
    private long lastPurge = Long.MIN_VALUE;
    private volatile RejectionSink sink;
    private volatile HeardSenders heard;
    // The listener thread's own: when each reason was last reported, and its count then.
    private final long[] reportedAt = new long[RejectReason.values().length];
    private final long[] reportedCount = new long[RejectReason.values().length];

    /** Creates a Listener decoding with {@code codec} into {@code table}. */
    public Listener(BeaconCodec codec, BeaconTable table) {
        this(codec, table, null);
    }

    /**
     * Creates a Listener that first checks each datagram's authentication trailer with
     * {@code verifier} (null: none), counting the refused ones by reason (issue 7).
     */
    public Listener(BeaconCodec codec, BeaconTable table, BeaconVerifier verifier) {
        this.codec = codec;
        this.table = table;
        this.verifier = verifier;
    }

    /**
     * Reports refusals to {@code rejections} and counts accepted beacons by sender in {@code
     * senders} (either may be null: none); call before the Listener's thread starts.
     */
    public void reportTo(RejectionSink rejections, HeardSenders senders) {
        this.sink = rejections;
        this.heard = senders;
    }

    /** Handles one datagram received at {@code now}. */
    public void onDatagram(byte[] data, int offset, int length, long now) {
        int beacon = length;
        if (verifier != null) {
            RejectReason refused = verifier.check(data, offset, length);
            if (refused != null) {
                DATAGRAMS.setRelease(this, datagrams + 1);
                reject(refused, null, now);
                purgeIfDue(now);
                return;
            }
            beacon = verifier.beaconLength();
        }
        onDecoded(codec.decode(data, offset, beacon), now);
    }

    /** Tells whether this Listener checks authentication trailers itself. */
    public boolean verifies() {
        return verifier != null;
    }

    /** Returns the verifier of authentication trailers, if this Listener has one. */
    public Optional<BeaconVerifier> verifier() {
        return Optional.ofNullable(verifier);
    }

    /**
     * Handles a datagram already decoded with this Listener's codec: a simulated channel that
     * hands the same bytes to many receivers decodes them once (the outcome is identical).
     */
    public void onDecoded(DecodeResult result, long now) {
        if (result instanceof DecodeResult.Decoded d) {
            count(table.offer(d.beacon(), now), d.beacon().senderId(), now);
        } else {
            DATAGRAMS.setRelease(this, datagrams + 1);
            DecodeResult.Rejected r = (DecodeResult.Rejected) result;
            reject(r.reason(), r.detail(), now);
        }
        purgeIfDue(now);
    }

    /**
     * Handles a well-formed datagram already decoded and dated, received at {@code
     * heard.receivedAtNanos()}: the same as {@link #onDecoded} of its beacon, except that the
     * table may keep {@code heard} itself (a simulated channel shares one among the receivers
     * of a frame).
     */
    public void onHeard(HeardBeacon heard) {
        count(table.offer(heard), heard.senderId(), heard.receivedAtNanos());
        purgeIfDue(heard.receivedAtNanos());
    }

    private void count(BeaconTable.Offer offer, long sender, long now) {
        DATAGRAMS.setRelease(this, datagrams + 1);
        switch (offer) {
            case STORED -> STORED.setRelease(this, stored + 1);
            case OWN -> OWN.setRelease(this, own + 1);
            case EMPTY -> EMPTY.setRelease(this, empty + 1);
            case OUTDATED -> OUTDATED.setRelease(this, outdated + 1);
            case FULL -> reject(RejectReason.TABLE_FULL, null, now);
            default -> throw new IllegalStateException("unknown offer result");
        }
        HeardSenders h = heard;
        if (h != null && (offer == BeaconTable.Offer.STORED
                || offer == BeaconTable.Offer.OUTDATED)) {
            h.count(sender, now);
        }
    }

    /**
     * Counts a refusal and reports it when due; {@code detail} null means the verifier's
     * (or the table's) own, built only then.
     */
    private void reject(RejectReason reason, String detail, long now) {
        int i = reason.ordinal();
        long total = rejected.incrementAndGet(i);
        RejectionSink s = sink;
        if (s == null || (reportedCount[i] != 0
                && now - reportedAt[i] < REJECTION_REPORT_NANOS)) {
            return;
        }
        String d = detail != null ? detail : reason == RejectReason.TABLE_FULL
                ? "the beacon table holds " + table.maxSenders() + " senders already"
                : verifier.describeLastRefusal();
        s.rejected(now, reason, total, total - reportedCount[i], d);
        reportedAt[i] = now;
        reportedCount[i] = total;
    }

    private void purgeIfDue(long now) {
        if (lastPurge == Long.MIN_VALUE || now - lastPurge >= PURGE_PERIOD_NANOS) {
            table.purge(now);
            lastPurge = now;
        }
    }

    private static VarHandle counter(String name) {
        try {
            return MethodHandles.lookup().findVarHandle(Listener.class, name, long.class);
        } catch (ReflectiveOperationException e) {
            throw new ExceptionInInitializerError(e);
        }
    }

    /** Returns the counters. */
    public Stats stats() {
        Map<RejectReason, Long> byReason = new EnumMap<>(RejectReason.class);
        for (RejectReason r : RejectReason.values()) {
            byReason.put(r, rejected.get(r.ordinal()));
        }
        return new Stats((long) DATAGRAMS.getAcquire(this), (long) STORED.getAcquire(this),
                (long) OWN.getAcquire(this), (long) EMPTY.getAcquire(this),
                (long) OUTDATED.getAcquire(this), Map.copyOf(byReason));
    }
}
