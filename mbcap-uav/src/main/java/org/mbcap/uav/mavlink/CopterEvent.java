package org.mbcap.uav.mavlink;

import org.mbcap.copter.FlightMode;

/** Something the MAVLink copter saw or did, for logs; {@code timeNanos} on its clock. */
public sealed interface CopterEvent {

    /** Returns when it happened [ns]. */
    long timeNanos();

    /**
     * The link to the flight controller came up or was lost (no heartbeat for the timeout, or
     * the transport closed); while it is down commands are refused.
     */
    record LinkChanged(long timeNanos, boolean up, String reason) implements CopterEvent {
    }

    /** The heartbeat reports a new flight mode. */
    record ModeChanged(long timeNanos, FlightMode from, FlightMode to) implements CopterEvent {
    }

    /** A requested mode was not confirmed by the heartbeat, after every retry or a refusal. */
    record ModeNotConfirmed(long timeNanos, FlightMode wanted, String reason)
            implements CopterEvent {
    }

    /** A command ended: answered by COMMAND_ACK, or given up. */
    record CommandDone(long timeNanos, int command, CommandResult result)
            implements CopterEvent {
    }

    /** The flight controller reached mission item {@code seq} (MISSION_ITEM_REACHED). */
    record ItemReached(long timeNanos, int seq) implements CopterEvent {
    }

    /** A STATUSTEXT from the flight controller ("PreArm: ...", "Reached command #2"). */
    record StatusText(long timeNanos, int severity, String text) implements CopterEvent {
    }

    /**
     * The flight controller rebooted: its clock (SYSTEM_TIME time_boot_ms) went back from
     * {@code fromMillis} to {@code toMillis}. It has forgotten its streams, mode and arming.
     */
    record Rebooted(long timeNanos, long fromMillis, long toMillis) implements CopterEvent {
    }

    /**
     * The planned speed could not be applied after the copter entered AUTO: every
     * DO_CHANGE_SPEED was answered {@code result}, so it flies WPNAV_SPEED instead.
     */
    record SpeedNotApplied(long timeNanos, double speed, CommandResult result)
            implements CopterEvent {
    }
}
