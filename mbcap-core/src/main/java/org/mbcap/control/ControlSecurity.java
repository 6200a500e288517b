package org.mbcap.control;

import java.time.Duration;
import java.util.Optional;

/**
 * How one side authenticates control messages: with the fleet key (sign everything sent,
 * accept only what is signed with it), or, for bench tests only, insecure (send unsigned,
 * accept anything well-formed). Either way the counter and time window rules apply.
 */
public final class ControlSecurity {

    private final FleetKey key;
    private final Duration window;

    private ControlSecurity(FleetKey key, Duration window) {
        if (window.isNegative() || window.isZero()) {
            throw new IllegalArgumentException("the time window must be > 0: " + window);
        }
        this.key = key;
        this.window = window;
    }

    /** Signs and checks with {@code key}, with the default time window. */
    public static ControlSecurity signed(FleetKey key) {
        return signed(key, ControlProtocol.DEFAULT_TIME_WINDOW);
    }

    /** Signs and checks with {@code key}, accepting messages sent within {@code window}. */
    public static ControlSecurity signed(FleetKey key, Duration window) {
        if (key == null) {
            throw new IllegalArgumentException("a key is required; use insecure() for none");
        }
        return new ControlSecurity(key, window);
    }

    /** Sends unsigned and accepts unsigned messages: anyone on the network may command. */
    public static ControlSecurity insecure() {
        return new ControlSecurity(null, ControlProtocol.DEFAULT_TIME_WINDOW);
    }

    /** Returns the fleet key, or empty when insecure. */
    public Optional<FleetKey> key() {
        return Optional.ofNullable(key);
    }

    /** Tells whether messages go unauthenticated. */
    public boolean isInsecure() {
        return key == null;
    }

    /** Returns how far a message's send time may be from this side's clock, either way. */
    public Duration window() {
        return window;
    }

    /** Returns a one-line description for logs ("fleet key 1a2b3c4d" or "INSECURE"). */
    public String describe() {
        return key == null ? "INSECURE (no fleet key: unauthenticated commands are obeyed)"
                : "fleet key " + key.idHex();
    }

    @Override
    public String toString() {
        return describe();
    }
}
