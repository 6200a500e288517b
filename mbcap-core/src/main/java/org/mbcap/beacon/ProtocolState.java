package org.mbcap.beacon;

import java.util.Optional;

/**
 * The states of the CollisionDetector state machine (paper Fig. 2), with the ids the beacon's
 * {@code mode} field carries (paper Fig. 3; reference §3.1, HEAD numbering 0..5).
 */
public enum ProtocolState {
    /** Flying the mission; risks are checked. */
    NORMAL(0, "Normal"),
    /** Stopped after a risk, waiting for the other UAV (Fig. 2 transitions a, b). */
    STAND_STILL(1, "Stand still"),
    /** The low-priority UAV moving to a safe spot off the other's path (transition d). */
    MOVING_ASIDE(2, "Moving aside"),
    /** The low-priority UAV holding still, granting right of way (transitions c, e). */
    GO_ON_PLEASE(3, "Go on, please"),
    /** The high-priority UAV passing the other (transition h); "Passing by" in the paper. */
    OVERTAKING(4, "Overtaking"),
    /** Terminal: the protocol failed to resolve a deadlock and the UAV lands. */
    EMERGENCY_LAND(5, "Emergency land");

    private static final ProtocolState[] BY_ID = values();

    private final int id;
    private final String label;

    ProtocolState(int id, String label) {
        this.id = id;
        this.label = label;
    }

    /** Returns the id sent on the wire. */
    public int id() {
        return id;
    }

    /** Returns the name the paper and the reference's logs use. */
    public String label() {
        return label;
    }

    /** Returns the state with wire id {@code id}, if there is one. */
    public static Optional<ProtocolState> fromId(int id) {
        return id >= 0 && id < BY_ID.length ? Optional.of(BY_ID[id]) : Optional.empty();
    }
}
