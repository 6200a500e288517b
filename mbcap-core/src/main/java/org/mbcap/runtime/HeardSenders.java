package org.mbcap.runtime;

import java.util.Map;
import java.util.Optional;
import java.util.TreeMap;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.LongAdder;

/**
 * Counts the beacons a UAV accepted from each other sender (the deployment's {@code
 * beacons_from} records: whom it heard, and how often), so a flight log tells a silent
 * neighbour from a broken network. Only beacons the Listener accepted are counted (decoded,
 * and with a fleet key authentic), so a stranger cannot add a sender; and it holds at most
 * {@code maxSenders}: a new sender beyond that is counted among the others, never in the place
 * of one already held. Thread-safe.
 */
public final class HeardSenders {

    /** The default bound: more neighbours than any fleet in range of one UAV. */
    public static final int DEFAULT_MAX_SENDERS = 256;

    private final int maxSenders;
    private final Map<Long, LongAdder> counts = new ConcurrentHashMap<>();
    private final Map<Long, GapHistogram> gaps = new ConcurrentHashMap<>();
    private final AtomicLong others = new AtomicLong();

    /** Counts up to {@code maxSenders} senders apart. */
    public HeardSenders(int maxSenders) {
        if (maxSenders < 1) {
            throw new IllegalArgumentException("maxSenders must be >= 1: " + maxSenders);
        }
        this.maxSenders = maxSenders;
    }

    /** Counts one accepted beacon of {@code sender}, received at {@code nowNanos}. */
    public void count(long sender, long nowNanos) {
        LongAdder n = counts.get(sender);
        if (n == null) {
            if (counts.size() >= maxSenders) {
                others.incrementAndGet();
                return;
            }
            n = counts.computeIfAbsent(sender, k -> new LongAdder());
            gaps.putIfAbsent(sender, new GapHistogram());
        }
        n.increment();
        gaps.get(sender).event(nowNanos);
    }

    /** Returns the gaps between the accepted beacons of {@code sender}, if it is held. */
    public Optional<GapHistogram> gaps(long sender) {
        return Optional.ofNullable(gaps.get(sender));
    }

    /** Returns the beacons accepted from each sender held, by id. */
    public Map<Long, Long> snapshot() {
        Map<Long, Long> out = new TreeMap<>();
        counts.forEach((id, n) -> out.put(id, n.sum()));
        return out;
    }

    /** Returns the beacons accepted from senders beyond the bound. */
    public long others() {
        return others.get();
    }
}
