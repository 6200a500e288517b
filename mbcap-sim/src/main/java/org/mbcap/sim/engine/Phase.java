package org.mbcap.sim.engine;

/**
 * The order of events that fall on the same instant: physics first, so every task sees the
 * world as it is at that instant, then the radio's deliveries, then the protocol's tasks,
 * then the observers. Ties within a phase keep insertion order (style.md §6.7).
 */
public enum Phase {
    /** Copter motion. */
    PHYSICS,
    /** Telemetry samples from the copters to their nodes. */
    TELEMETRY,
    /** Frames ending on the channel: datagrams handed to receivers. */
    RADIO,
    /** Beaconing tasks. */
    BEACONING,
    /** CollisionDetector tasks. */
    DETECTOR,
    /** Ground-truth observers: collision monitor, recorders, progress. */
    MONITOR
}
