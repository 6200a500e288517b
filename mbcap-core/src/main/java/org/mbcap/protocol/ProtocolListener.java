package org.mbcap.protocol;

/** Receives the {@link ProtocolEvent}s of one or more UAVs; must not block. */
@FunctionalInterface
public interface ProtocolListener {

    /** A listener that ignores everything. */
    ProtocolListener IGNORE = e -> { };

    /** Handles one event. */
    void onEvent(ProtocolEvent event);
}
