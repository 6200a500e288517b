package org.mbcap.runtime;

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
 * <p>One datagram at a time: its {@link UavNode} serialises them. {@link #stats()} may be read
 * from any thread.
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

    /** Indices into {@link #counts}, after one per {@link RejectReason}. */
    private static final int DATAGRAMS = RejectReason.values().length;
    private static final int STORED = DATAGRAMS + 1;
    private static final int OWN = DATAGRAMS + 2;
    private static final int EMPTY = DATAGRAMS + 3;
    private static final int OUTDATED = DATAGRAMS + 4;

    private final BeaconCodec codec;
    private final BeaconTable table;
    private final BeaconVerifier verifier;
    /** The counts by reason, then datagrams, stored, own, empty and outdated. */
    private final AtomicLongArray counts = new AtomicLongArray(OUTDATED + 1);
    private long lastPurge = Long.MIN_VALUE;
    private volatile RejectionSink sink;
    private volatile HeardSenders heard;
    // Its node's own: when each reason was last reported, and its count then.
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
     * senders} (either may be null: none); call before the first datagram.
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
                counts.incrementAndGet(DATAGRAMS);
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
            counts.incrementAndGet(DATAGRAMS);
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
        counts.incrementAndGet(DATAGRAMS);
        switch (offer) {
            case STORED -> counts.incrementAndGet(STORED);
            case OWN -> counts.incrementAndGet(OWN);
            case EMPTY -> counts.incrementAndGet(EMPTY);
            case OUTDATED -> counts.incrementAndGet(OUTDATED);
            case FULL -> reject(RejectReason.TABLE_FULL, null, now);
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
        long total = counts.incrementAndGet(i);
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

    /** Returns the counters. */
    public Stats stats() {
        Map<RejectReason, Long> byReason = new EnumMap<>(RejectReason.class);
        for (RejectReason r : RejectReason.values()) {
            byReason.put(r, counts.get(r.ordinal()));
        }
        return new Stats(counts.get(DATAGRAMS), counts.get(STORED), counts.get(OWN),
                counts.get(EMPTY), counts.get(OUTDATED), Map.copyOf(byReason));
    }
}
