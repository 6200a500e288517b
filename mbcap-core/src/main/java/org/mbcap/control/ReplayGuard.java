package org.mbcap.control;

import java.time.Duration;
import java.util.HashMap;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;

/**
 * Refuses stale and replayed messages (docs/protocol.md, "Freshness"): a message must be sent
 * within the time window around this side's clock, and its counter must be above the last one
 * accepted from its sender. Senders silent for two windows are forgotten: any message of theirs
 * that could still be replayed is outside the window by then. At most {@code maxSenders} are
 * remembered: beyond that the one accepted least recently goes, at a constant cost a message
 * (with a key only key holders get this far; {@code --insecure} lets anyone, and this bound
 * is what keeps a flood of fresh sender ids from growing it). The counters accepted can be
 * {@linkplain #snapshot() saved} and {@linkplain #restore restored}, so a UAV that restarts
 * still refuses a command it obeyed before (issue 23, attack 6). Thread-safe.
 */
public final class ReplayGuard {

    /** Default number of senders remembered. */
    public static final int DEFAULT_MAX_SENDERS = 1024;
    /** Shortest interval between two log lines about forgotten senders [ms]. */
    static final long FORGET_LOG_INTERVAL_MILLIS = 10_000;

    private static final System.Logger LOG = System.getLogger(ReplayGuard.class.getName());

    private record Seen(long counter, long atMillis) {
    }

    private final long windowMillis;
    private final int maxSenders;
    /** Least recently accepted first: an accepted message moves its sender to the end. */
    private final LinkedHashMap<Long, Seen> last = new LinkedHashMap<>();
    private long forgotten;
    private long forgottenLogged;
    private long forgetLoggedAt = Long.MIN_VALUE;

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
        last.remove(sender);
        last.put(sender, new Seen(counter, nowMillis));
        forget(nowMillis);
        return Optional.empty();
    }

    /** Returns how many senders are remembered. */
    public synchronized int senders() {
        return last.size();
    }

    /** Returns the last counter accepted from each sender remembered. */
    public synchronized Map<Long, Long> snapshot() {
        Map<Long, Long> out = new HashMap<>();
        last.forEach((id, s) -> out.put(id, s.counter()));
        return out;
    }

    /**
     * Remembers {@code counters} (sender id to the last counter accepted, as {@link
     * #snapshot()} gave them) as accepted at {@code nowMillis}, keeping the higher counter
     * where this guard knows the sender already: a restarted UAV refuses what it obeyed before
     * its restart for two windows, after which any such message is stale anyway.
     */
    public synchronized void restore(Map<Long, Long> counters, long nowMillis) {
        counters.forEach((id, c) -> {
            Seen seen = last.get(id);
            if (seen == null || c > seen.counter()) {
                last.remove(id);
                last.put(id, new Seen(c, nowMillis));
            }
        });
        forget(nowMillis);
    }

    /**
     * Forgets, from the least recently accepted end, the senders silent for two windows and
     * then as many as the bound asks: a constant cost per message on the average.
     */
    private void forget(long nowMillis) {
        Iterator<Seen> oldest = last.values().iterator();
        int dropped = 0;
        while (oldest.hasNext()) {
            Seen s = oldest.next();
            boolean silent = nowMillis - s.atMillis() > 2 * windowMillis;
            if (!silent && last.size() <= maxSenders) {
                break;
            }
            oldest.remove();
            if (!silent) {
                dropped++;
            }
        }
        if (dropped == 0) {
            return;
        }
        forgotten += dropped;
        if (forgetLoggedAt == Long.MIN_VALUE
                || nowMillis - forgetLoggedAt >= FORGET_LOG_INTERVAL_MILLIS) {
            LOG.log(System.Logger.Level.WARNING, "more than " + maxSenders + " senders within "
                    + "two time windows: forgot " + (forgotten - forgottenLogged) + " of them, "
                    + "least recently heard first");
            forgetLoggedAt = nowMillis;
            forgottenLogged = forgotten;
        }
    }
}
