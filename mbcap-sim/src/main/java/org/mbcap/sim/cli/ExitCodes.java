package org.mbcap.sim.cli;

/** The exit codes of every mbcap command (style.md §6.9), listed in each command's help. */
public final class ExitCodes {

    /** The command did what was asked. */
    public static final int OK = 0;
    /** An internal error: a bug; the message says what happened. */
    public static final int INTERNAL = 1;
    /** The command line is wrong. */
    public static final int USAGE = 2;
    /** An input file (scenario, mission, parameters) is wrong; the message names it. */
    public static final int BAD_INPUT = 3;
    /** A link or device (serial port, socket) is unavailable. */
    public static final int UNAVAILABLE = 4;
    /** The run completed but failed its own check (a collision, a UAV that did not finish). */
    public static final int CHECK_FAILED = 5;
    /**
     * A run over MAVLink ended, but some UAV could not fly as planned: its autopilot was not
     * ready or did not arm within the start-up timeout, its mission upload failed, it lost
     * its autopilot in flight, or its flight controller rebooted or disarmed in the air. The
     * summary, metrics.json ({@code failure}) and events.jsonl ({@code flight_failed}) name it.
     */
    public static final int UAV_NOT_FLOWN = 6;
    /**
     * A study's records are incomplete or in the way: runs missing or failed, another study's
     * or another build's records in the folder (merge, status, a shard).
     */
    public static final int INCOMPLETE = 7;
    /** The run was interrupted (Ctrl-C); outputs so far are written. */
    public static final int INTERRUPTED = 130;

    private ExitCodes() {
    }
}
