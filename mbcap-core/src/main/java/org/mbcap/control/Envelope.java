package org.mbcap.control;

/**
 * One control message with the header every message carries (docs/protocol.md).
 *
 * @param senderId the UAV id (status, ack) or the companion's id (command)
 * @param counter the sender's message counter: strictly increasing, so a replay is refused
 * @param sentAtMillis the sender's wall clock at sending [ms since the Unix epoch]
 * @param message the body
 */
public record Envelope(long senderId, long counter, long sentAtMillis, ControlMessage message) {

    /** Checks the fields. */
    public Envelope {
        if (message == null) {
            throw new IllegalArgumentException("message is required");
        }
        if (counter <= 0) {
            throw new IllegalArgumentException("counter must be > 0: " + counter);
        }
    }
}
