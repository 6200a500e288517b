package org.mbcap.control;

import java.util.Map;

/**
 * What a {@link ControlInbox} did with the datagrams it got.
 *
 * @param accepted messages handed on
 * @param ignored well-formed datagrams of a kind this side does not handle (a UAV hears the
 *     others' status, a companion its own commands)
 * @param dropped dropped datagrams by reason
 */
public record InboxStats(long accepted, long ignored, Map<DropReason, Long> dropped) {

    /** Copies the map. */
    public InboxStats {
        dropped = Map.copyOf(dropped);
    }

    /** Returns the dropped datagrams, all reasons together. */
    public long droppedTotal() {
        return dropped.values().stream().mapToLong(Long::longValue).sum();
    }

    /** Returns the datagrams dropped for {@code reason}. */
    public long dropped(DropReason reason) {
        return dropped.getOrDefault(reason, 0L);
    }
}
