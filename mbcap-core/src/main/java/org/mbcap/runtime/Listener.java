package org.mbcap.runtime;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.util.EnumMap;
import java.util.Map;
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
        if (result instanceof DecodeResult.Decoded d) {
            count(table.offer(d.beacon(), now));
        } else {
            DATAGRAMS.setRelease(this, datagrams + 1);
            rejected.incrementAndGet(((DecodeResult.Rejected) result).reason().ordinal());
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
        count(table.offer(heard));
        purgeIfDue(heard.receivedAtNanos());
    }

    private void count(BeaconTable.Offer offer) {
        DATAGRAMS.setRelease(this, datagrams + 1);
        switch (offer) {
            case STORED -> STORED.setRelease(this, stored + 1);
            case OWN -> OWN.setRelease(this, own + 1);
            case EMPTY -> EMPTY.setRelease(this, empty + 1);
            case OUTDATED -> OUTDATED.setRelease(this, outdated + 1);
            default -> throw new IllegalStateException("unknown offer result");
        }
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
