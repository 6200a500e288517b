package org.mbcap.uav.mavlink;

/**
 * How the flight controller answered a command: MAVLink's MAV_RESULT values, plus the two
 * outcomes with no answer at all.
 */
public enum CommandResult {
    ACCEPTED(0),
    TEMPORARILY_REJECTED(1),
    DENIED(2),
    UNSUPPORTED(3),
    FAILED(4),
    IN_PROGRESS(5),
    CANCELLED(6),
    /** No COMMAND_ACK came after every retry. */
    NO_ACK(-1),
    /** The link was down, so the command was not sent (or not answered before it fell). */
    LINK_DOWN(-2),
    /** A MAV_RESULT this enum does not know. */
    UNKNOWN(-3);

    private final int mavResult;

    CommandResult(int mavResult) {
        this.mavResult = mavResult;
    }

    /** Returns the MAV_RESULT value, negative for the outcomes without an ACK. */
    public int mavResult() {
        return mavResult;
    }

    /** Returns the result for MAV_RESULT {@code value}, or {@link #UNKNOWN}. */
    public static CommandResult fromMavResult(int value) {
        for (CommandResult r : values()) {
            if (r.mavResult == value && value >= 0) {
                return r;
            }
        }
        return UNKNOWN;
    }
}
