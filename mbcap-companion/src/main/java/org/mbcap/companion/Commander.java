package org.mbcap.companion;

import java.io.IOException;
import java.security.SecureRandom;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.TreeSet;
import org.mbcap.control.Ack;
import org.mbcap.control.Action;
import org.mbcap.control.Command;
import org.mbcap.control.StatusReport;
import org.mbcap.control.Target;

/**
 * Sends one command and collects the acks (docs/protocol.md, "Commands and acks"): the
 * command goes out again every retry interval, as the same request, until every UAV meant has
 * acked or the timeout passes. For {@code --all}, the UAVs meant are those heard (status or
 * ack) while waiting, which lasts at least one status period and a half, and at least 1.2 s
 * after the first UAV is heard, so every UAV on the air is heard once.
 */
final class Commander {

    /** How long an {@code --all} command waits at least, to hear every UAV's 1 Hz status. */
    static final long LEARN_FLEET_MILLIS = 1500;
    /**
     * How long an {@code --all} command listens after the first UAV is heard: every UAV on the
     * air sends a status within a second, so the fleet is known by then even if the UAVs only
     * came up after the command was first sent.
     */
    static final long AFTER_FIRST_HEARD_MILLIS = 1200;

    private final FleetLink link;
    private final long retryMillis;
    private final long timeoutMillis;

    Commander(FleetLink link, long retryMillis, long timeoutMillis) {
        this.link = link;
        this.retryMillis = retryMillis;
        this.timeoutMillis = timeoutMillis;
    }

    /** Sends {@code action} to {@code target} and waits for the acks. */
    CommandReport send(Action action, Target target) throws IOException {
        long requestId = 1 + (new SecureRandom().nextLong() >>> 2);
        Command command = new Command(requestId, action, target);
        TreeSet<Long> meant = new TreeSet<>();
        if (!target.all()) {
            meant.add(target.uavId());
        }
        Map<Long, Ack> acks = new HashMap<>();
        long start = System.nanoTime();
        long end = start + timeoutMillis * 1_000_000L;
        long learnEnd = start + (target.all() ? LEARN_FLEET_MILLIS * 1_000_000L : 0);
        long nextSend = start;
        int sends = 0;
        while (true) {
            long now = System.nanoTime();
            boolean allAcked = !meant.isEmpty() && acks.keySet().containsAll(meant);
            if (now >= end || (allAcked && now >= learnEnd)) {
                break;
            }
            if (now >= nextSend) {
                if (sends == 0 || !allAcked) {
                    link.send(command);
                    sends++;
                }
                nextSend = now + retryMillis * 1_000_000L;
            }
            long wait = Math.min(nextSend, allAcked ? learnEnd : end) - now;
            Optional<FleetLink.Heard> h = link.receive(Math.max(1, wait / 1_000_000L));
            if (h.isEmpty()) {
                continue;
            }
            long sender = h.get().envelope().senderId();
            if (target.all() && meant.isEmpty() && target.includes(sender)) {
                learnEnd = Math.max(learnEnd, h.get().atNanos()
                        + AFTER_FIRST_HEARD_MILLIS * 1_000_000L);
            }
            if (h.get().envelope().message() instanceof StatusReport && target.includes(sender)) {
                meant.add(sender);
            } else if (h.get().envelope().message() instanceof Ack a
                    && a.commanderId() == link.companionId() && a.requestId() == requestId
                    && target.includes(sender)) {
                meant.add(sender);
                acks.putIfAbsent(sender, a);
            }
        }
        List<Long> silent = meant.stream().filter(id -> !acks.containsKey(id)).toList();
        return new CommandReport(action, target, requestId, sends, acks, silent);
    }
}
