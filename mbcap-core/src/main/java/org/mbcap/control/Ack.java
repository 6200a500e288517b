package org.mbcap.control;

/**
 * A UAV's answer to one command request; its sender is the UAV.
 *
 * @param commanderId the sender id of the command answered (the companion)
 * @param requestId the command's request id
 * @param action the command's action
 * @param outcome done or refused
 * @param state the UAV's node state after the command
 * @param detail what happened, or why not, for the pilot (at most {@link #MAX_DETAIL_BYTES}
 *     bytes of UTF-8)
 */
public record Ack(long commanderId, long requestId, Action action, Outcome outcome,
        NodeState state, String detail) implements ControlMessage {

    /** Longest detail on the wire [bytes of UTF-8]. */
    public static final int MAX_DETAIL_BYTES = 120;

    /** Checks the fields are present and the detail fits. */
    public Ack {
        if (action == null || outcome == null || state == null || detail == null) {
            throw new IllegalArgumentException("action, outcome, state and detail are required");
        }
        WireText.check("detail", detail, MAX_DETAIL_BYTES);
    }

    @Override
    public MessageType type() {
        return MessageType.ACK;
    }
}
