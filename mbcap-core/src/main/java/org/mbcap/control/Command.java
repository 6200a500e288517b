package org.mbcap.control;

/**
 * A companion's command. Every retry of one request carries the same {@code requestId}, in a
 * new message (new counter, new time), so a UAV executes a request once and answers each retry
 * with the same ack.
 *
 * @param requestId chosen by the companion, the same for all retries of this request
 * @param action what to do
 * @param target whom it is for
 */
public record Command(long requestId, Action action, Target target) implements ControlMessage {

    /** Checks the fields are present. */
    public Command {
        if (action == null || target == null) {
            throw new IllegalArgumentException("action and target are required");
        }
    }

    @Override
    public MessageType type() {
        return MessageType.COMMAND;
    }
}
