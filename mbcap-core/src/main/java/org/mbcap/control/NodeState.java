package org.mbcap.control;

import java.util.Optional;

/**
 * Where a UAV is in an experiment, as its status reports it (the reference's ArduSim states of
 * §10, reduced to what a pilot needs to know).
 */
public enum NodeState {
    /** Not set up yet: waiting for {@code setup}. */
    CONFIGURING(0, "configuring"),
    /** Set up: waiting for {@code start}. */
    READY(1, "ready"),
    /** Started: taking off, flying, or holding. */
    FLYING(2, "flying"),
    /** On the ground after flying, its mission not finished (landed by a command). */
    LANDED(3, "landed"),
    /** On the ground with its mission flown. */
    FINISHED(4, "finished"),
    /** No telemetry from the flight controller for {@link ControlProtocol#LINK_LOST_AFTER}. */
    LINK_LOST(5, "link lost");

    private final int code;
    private final String label;

    NodeState(int code, String label) {
        this.code = code;
        this.label = label;
    }

    /** Returns the wire code. */
    public int code() {
        return code;
    }

    /** Returns the name shown to the pilot. */
    public String label() {
        return label;
    }

    /** Returns the state with wire code {@code code}, if any. */
    public static Optional<NodeState> fromCode(int code) {
        for (NodeState s : values()) {
            if (s.code == code) {
                return Optional.of(s);
            }
        }
        return Optional.empty();
    }
}
