package org.mbcap.runtime;

import java.util.EnumMap;
import java.util.Map;
import java.util.concurrent.atomic.AtomicLongArray;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.BeaconTable;
import org.mbcap.beacon.BeaconVerifier;
import org.mbcap.beacon.DecodeResult;
import org.mbcap.beacon.RejectReason;

/**
 * The Listener task (paper §4.1; reference §2.3): decodes every datagram, drops and counts
 * the malformed ones by reason, and keeps the newest beacon per sender in the {@link
 * BeaconTable}. Every {@code purgePeriod} it forgets expired beacons. It never throws for any
 * datagram content.
 *
 * <p>One thread calls {@link #onDatagram}; {@link #stats()} may be read from any.
 */
public final class Listener {

    /** How often expired beacons are purged (reference §1.2: 2 s). */
    public static final long PURGE_PERIOD_NANOS = 2_000_000_000L;

    /** What the Listener did with the datagrams it got. */
    public record Stats(long datagrams, long stored, long own, long empty, long outdated,
            Map<RejectReason, Long> rejected) {

        /** Returns the datagrams dropped as malformed, all reasons together. */
        public long rejectedTotal() {
            return rejected.values().stream().mapToLong(Long::longValue).sum();
        }
    }

    private final BeaconCodec codec;
    private final BeaconTable table;
    private final BeaconVerifier verifier;
    // One writer (the listener thread): volatile fields, next to the table reference, rather
    // than an atomic array elsewhere in memory, keep a delivery to one cache line here.
    private volatile long datagrams;
    private volatile long stored;
    private volatile long own;
    private volatile long empty;
    private volatile long outdated;
    private final AtomicLongArray rejected = new AtomicLongArray(RejectReason.values().length);
    private long lastPurge = Long.MIN_VALUE;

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

    /** Handles one datagram received at {@code now}. */
    public void onDatagram(byte[] data, int offset, int length, long now) {
        int beacon = length;
        if (verifier != null) {
            RejectReason refused = verifier.check(data, offset, length);
            if (refused != null) {
                onDecoded(new DecodeResult.Rejected(refused, "beacon authentication"), now);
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

    /**
     * Handles a datagram already decoded with this Listener's codec: a simulated channel that
     * hands the same bytes to many receivers decodes them once (the outcome is identical).
     */
    public void onDecoded(DecodeResult result, long now) {
        datagrams++;
        if (result instanceof DecodeResult.Decoded d) {
            switch (table.offer(d.beacon(), now)) {
                case STORED -> stored++;
                case OWN -> own++;
                case EMPTY -> empty++;
                case OUTDATED -> outdated++;
                default -> throw new IllegalStateException("unknown offer result");
            }
        } else {
            rejected.incrementAndGet(((DecodeResult.Rejected) result).reason().ordinal());
        }
        if (lastPurge == Long.MIN_VALUE || now - lastPurge >= PURGE_PERIOD_NANOS) {
            table.purge(now);
            lastPurge = now;
        }
    }

    /** Returns the counters. */
    public Stats stats() {
        Map<RejectReason, Long> byReason = new EnumMap<>(RejectReason.class);
        for (RejectReason r : RejectReason.values()) {
            byReason.put(r, rejected.get(r.ordinal()));
        }
        return new Stats(datagrams, stored, own, empty, outdated, Map.copyOf(byReason));
    }
}
