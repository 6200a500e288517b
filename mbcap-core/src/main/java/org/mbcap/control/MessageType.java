package org.mbcap.control;

import java.util.Optional;

/** The three kinds of control message, with their wire codes. */
public enum MessageType {
    /** UAV to companion, every second. */
    STATUS(1),
    /** Companion to UAVs. */
    COMMAND(2),
    /** UAV to companion, answering one command. */
    ACK(3);

    private final int code;

    MessageType(int code) {
        this.code = code;
    }

    /** Returns the wire code. */
    public int code() {
        return code;
    }

    /** Returns the type with wire code {@code code}, if any. */
    public static Optional<MessageType> fromCode(int code) {
        for (MessageType t : values()) {
            if (t.code == code) {
                return Optional.of(t);
            }
        }
        return Optional.empty();
    }
}
