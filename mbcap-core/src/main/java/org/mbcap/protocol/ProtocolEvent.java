package org.mbcap.protocol;

import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.UtmPoint;

/** Something the protocol did or saw, for logs and metrics; {@code timeNanos} on the node. */
public sealed interface ProtocolEvent {

    /** Returns when it happened [ns]. */
    long timeNanos();

    /** Returns the UAV it happened to. */
    long uavId();

    /** The state machine moved (paper Fig. 2); {@code otherId} is the UAV involved or -1. */
    record StateChanged(long timeNanos, long uavId, ProtocolState from, ProtocolState to,
            long otherId, String reason) implements ProtocolEvent {
    }

    /** A collision risk with {@code otherId} at own predicted point {@code location} (§4.4). */
    record RiskDetected(long timeNanos, long uavId, long otherId, UtmPoint location)
            implements ProtocolEvent {
    }

    /** A command was handed to the copter ({@code accepted}) or could not be. */
    record CommandIssued(long timeNanos, long uavId, String command, boolean accepted)
            implements ProtocolEvent {
    }
}
