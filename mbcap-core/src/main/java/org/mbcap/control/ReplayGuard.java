package org.mbcap.control;

import java.time.Duration;
import java.util.HashMap;
import java.util.Iterator;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;

/**
 * Refuses stale and replayed messages (docs/protocol.md, "Freshness"): a message must be sent
 * within the time window around this side's clock, and its counter must be above the last one
 * accepted from its sender. Senders silent for two windows are forgotten: any message of theirs
 * that could still be replayed is outside the window by then. Thread-safe.
 */
public final class ReplayGuard {

    /** Default number of senders remembered. */
    public static final int DEFAULT_MAX_SENDERS = 1024;

    private static final System.Logger LOG = System.getLogger(ReplayGuard.class.getName());

    private record Seen(long counter, long atMillis) {
    }

    private final long windowMillis;
    private final int maxSenders;
    private final Map<Long, Seen> last = new HashMap<>();

    /** Creates a guard with time window {@code window} remembering up to {@code maxSenders}. */
    public ReplayGuard(Duration window, int maxSenders) {
        if (window.isNegative() || window.isZero() || maxSenders < 1) {
            throw new IllegalArgumentException("window must be > 0 and maxSenders >= 1");
        }
        this.windowMillis = window.toMillis();
        this.maxSenders = maxSenders;
    }

    /**
     * Checks a message from {@code sender} with {@code counter}, sent at {@code sentAtMillis},
     * received at {@code nowMillis}; if it passes, remembers its counter.
     *
     * @return empty if fresh, else the rejection
     */
    public synchronized Optional<ControlDecode.Rejected> check(long sender, long counter,
            long sentAtMillis, long nowMillis) {
        long age = nowMillis - sentAtMillis;
        if (age > windowMillis || -age > windowMillis) {
            return Optional.of(new ControlDecode.Rejected(DropReason.STALE, String.format(
                    Locale.ROOT, "sent %.1f s %s, the window is %.0f s (are the clocks set?)",
                    Math.abs(age) / 1000.0, age >= 0 ? "ago" : "in the future",
                    windowMillis / 1000.0)));
        }
        Seen seen = last.get(sender);
        if (seen != null && counter <= seen.counter()) {
            return Optional.of(new ControlDecode.Rejected(DropReason.REPLAYED, "counter "
                    + counter + " not above " + seen.counter() + " from sender " + sender));
        }
        last.put(sender, new Seen(counter, nowMillis));
        if (last.size() > maxSenders) {
            forget(nowMillis);
        }
        return Optional.empty();
    }

    /** Returns how many senders are remembered. */
    public synchronized int senders() {
        return last.size();
    }

    private void forget(long nowMillis) {
        last.values().removeIf(s -> nowMillis - s.atMillis() > 2 * windowMillis);
        if (last.size() <= maxSenders) {
            return;
        }
        // Only key holders get this far; still, never grow without bound.
        Iterator<Map.Entry<Long, Seen>> oldest = last.entrySet().stream()
                .sorted((a, b) -> Long.compare(a.getValue().atMillis(), b.getValue().atMillis()))
                .limit(last.size() - maxSenders).toList().iterator();
        while (oldest.hasNext()) {
            Map.Entry<Long, Seen> e = oldest.next();
            last.remove(e.getKey());
            LOG.log(System.Logger.Level.WARNING, "more than " + maxSenders + " senders within "
                    + "two time windows: forgot sender " + e.getKey());
        }
    }
}
