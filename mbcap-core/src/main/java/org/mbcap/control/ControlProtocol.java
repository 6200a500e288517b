package org.mbcap.control;

import java.time.Duration;

/** The constants of the control protocol (docs/protocol.md). */
public final class ControlProtocol {

    /**
     * The version this code speaks; a message of any other version is dropped. Version 2 added
     * the UTM zone to the status, so a person can read its position.
     */
    public static final int VERSION = 2;
    /**
     * The default UDP port of the control protocol, for status, commands and acks alike; next
     * to the beacon port 14650 (reference §2.3) and distinct from it.
     */
    public static final int DEFAULT_PORT = 14655;
    /** Largest datagram accepted; longer ones are dropped as oversized [bytes]. */
    public static final int MAX_DATAGRAM_BYTES = 512;
    /** How far a message's send time may be from the receiver's clock, either way. */
    public static final Duration DEFAULT_TIME_WINDOW = Duration.ofSeconds(30);
    /** How often a UAV sends its status (reference §10: every 1000 ms). */
    public static final Duration STATUS_PERIOD = Duration.ofSeconds(1);
    /** A UAV whose flight controller has sent no telemetry for this long reports link lost. */
    public static final Duration LINK_LOST_AFTER = Duration.ofSeconds(3);

    private ControlProtocol() {
    }
}
