package org.mbcap.control;

import java.util.Locale;
import java.util.Optional;

/** What the companion can ask a UAV to do (docs/protocol.md, "What each command does"). */
public enum Action {
    /** Prepare the experiment (configuring to ready). */
    SETUP(1),
    /** Take off and fly the mission under MBCAP (ready to flying). */
    START(2),
    /** Stop and hover; the protocol is paused. */
    HOLD(3),
    /** End a hold: the protocol goes on where it was. */
    RESUME(4),
    /** Land where it is; the protocol stops. */
    LAND(5),
    /** Return to launch and land; the protocol stops. */
    RTL(6),
    /** Hand control back to the pilot: release overrides, LOITER, the protocol stops. */
    RECOVER(7);

    private final int code;

    Action(int code) {
        this.code = code;
    }

    /** Returns the wire code. */
    public int code() {
        return code;
    }

    /** Returns the command's name on the command line ({@code land}, {@code rtl}, ...). */
    public String label() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** Returns the action with wire code {@code code}, if any. */
    public static Optional<Action> fromCode(int code) {
        for (Action a : values()) {
            if (a.code == code) {
                return Optional.of(a);
            }
        }
        return Optional.empty();
    }
}
