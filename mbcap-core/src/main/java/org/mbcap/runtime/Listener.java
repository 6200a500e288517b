package org.mbcap.runtime;

import java.util.EnumMap;
import java.util.Map;
import java.util.concurrent.atomic.AtomicLongArray;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.BeaconTable;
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

    private static final int DATAGRAMS = 0;
    private static final int STORED = 1;
    private static final int OWN = 2;
    private static final int EMPTY = 3;
    private static final int OUTDATED = 4;
    private static final int REJECTED = 5;

    private final BeaconCodec codec;
    private final BeaconTable table;
    private final AtomicLongArray counts =
            new AtomicLongArray(REJECTED + RejectReason.values().length);
    private long lastPurge = Long.MIN_VALUE;

    /** Creates a Listener decoding with {@code codec} into {@code table}. */
    public Listener(BeaconCodec codec, BeaconTable table) {
        this.codec = codec;
        this.table = table;
    }

    /** Handles one datagram received at {@code now}. */
    public void onDatagram(byte[] data, int offset, int length, long now) {
        onDecoded(codec.decode(data, offset, length), now);
    }

    /**
     * Handles a datagram already decoded with this Listener's codec: a simulated channel that
     * hands the same bytes to many receivers decodes them once (the outcome is identical).
     */
    public void onDecoded(DecodeResult result, long now) {
        counts.incrementAndGet(DATAGRAMS);
        if (result instanceof DecodeResult.Decoded d) {
            switch (table.offer(d.beacon(), now)) {
                case STORED -> counts.incrementAndGet(STORED);
                case OWN -> counts.incrementAndGet(OWN);
                case EMPTY -> counts.incrementAndGet(EMPTY);
                case OUTDATED -> counts.incrementAndGet(OUTDATED);
                default -> throw new IllegalStateException("unknown offer result");
            }
        } else {
            counts.incrementAndGet(REJECTED + ((DecodeResult.Rejected) result).reason().ordinal());
        }
        if (lastPurge == Long.MIN_VALUE || now - lastPurge >= PURGE_PERIOD_NANOS) {
            table.purge(now);
            lastPurge = now;
        }
    }

    /** Returns the counters. */
    public Stats stats() {
        Map<RejectReason, Long> rejected = new EnumMap<>(RejectReason.class);
        for (RejectReason r : RejectReason.values()) {
            rejected.put(r, counts.get(REJECTED + r.ordinal()));
        }
        return new Stats(counts.get(DATAGRAMS), counts.get(STORED), counts.get(OWN),
                counts.get(EMPTY), counts.get(OUTDATED), Map.copyOf(rejected));
    }
}
