package org.mbcap.control;

import java.util.Optional;

/** How a UAV answered a command. */
public enum Outcome {
    /** Done (or already so): the ack's detail says which. */
    DONE(0),
    /** Refused: the ack's detail says why, and nothing changed. */
    REFUSED(1);

    private final int code;

    Outcome(int code) {
        this.code = code;
    }

    /** Returns the wire code. */
    public int code() {
        return code;
    }

    /** Returns the outcome with wire code {@code code}, if any. */
    public static Optional<Outcome> fromCode(int code) {
        for (Outcome o : values()) {
            if (o.code == code) {
                return Optional.of(o);
            }
        }
        return Optional.empty();
    }
}
