package org.mbcap.protocol;

/**
 * Whether the state machine drives the copter: the fleet companion can pause it ({@code hold})
 * or stop it for good ({@code land}, {@code rtl}, {@code recover}) while the beacons go on, so
 * the others still see the UAV (docs/protocol.md, "What each command does").
 */
public enum ProtocolActivity {
    /** Running: the state machine steps and commands the copter (the normal case). */
    ACTIVE,
    /** On hold: the state is frozen and nothing is commanded until the companion resumes. */
    PAUSED,
    /** Stopped for good: the pilot or a landing has the copter; the state stays frozen. */
    STOPPED
}
