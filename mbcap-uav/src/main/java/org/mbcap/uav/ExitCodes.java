package org.mbcap.uav;

import java.util.LinkedHashMap;
import java.util.Map;
import picocli.CommandLine;

/**
 * The exit codes of {@code mbcap-uav.jar} (style.md §6.9): one table, from which its help is
 * generated ({@link #describe}). A new code is a new row here.
 */
public final class ExitCodes {

    /** The flight finished: landed and disarmed (or nothing to fly). */
    public static final int OK = 0;
    /** An internal error: a bug; the message says what happened. */
    public static final int INTERNAL = 1;
    /** The command line is wrong; the message names the option. */
    public static final int USAGE = 2;
    /** An input file (mission, configuration) is wrong; the message names it and the line. */
    public static final int BAD_INPUT = 3;
    /**
     * The flight controller or the network is unavailable or refused the set-up: not ready,
     * or it did not arm and take off within the start-up timeout, or it refused the planned
     * speed after the take-off (then it was landed).
     */
    public static final int UNAVAILABLE = 4;
    /**
     * The pre-flight checks refused to start (PreflightCheck): the copter is armed or in the
     * air, or the mission's first waypoint is farther from its home than allowed ({@code
     * --force} overrides that one). Nothing was sent to the flight controller's mission.
     */
    public static final int PREFLIGHT_REFUSED = 5;
    /**
     * The flight did not end as planned: the flight controller rebooted or disarmed in the
     * air, or came back disarmed after losing its link in flight (not "landed and disarmed").
     */
    public static final int FLIGHT_FAILED = 6;
    /**
     * Out of memory: the jar halted at once (HeapGuard), for systemd to restart it
     * (docs/deploy-raspberry-pi.md); never a hang with dead protocol threads.
     */
    public static final int OUT_OF_MEMORY = 10;
    /** Stopped by a signal (SIGINT 130, SIGTERM 143, set by the JVM); logs are flushed. */
    public static final int INTERRUPTED = 130;

    /** Every code and what it means, in order; the help lists them all. */
    static final Map<String, String> TABLE = new LinkedHashMap<>();

    static {
        TABLE.put(Integer.toString(OK), "landed and disarmed (or stopped before take-off)");
        TABLE.put(Integer.toString(INTERNAL), "internal error (a bug; the message says what"
                + " happened)");
        TABLE.put(Integer.toString(USAGE), "bad command line (the message names the option)");
        TABLE.put(Integer.toString(BAD_INPUT), "bad mission, configuration or fleet key file"
                + " (the message names the file and the line)");
        TABLE.put(Integer.toString(UNAVAILABLE), "flight controller or network unavailable, or"
                + " set-up refused (not ready, or not armed and off the ground within"
                + " --startup-timeout)");
        TABLE.put(Integer.toString(PREFLIGHT_REFUSED), "pre-flight check refused: the copter is"
                + " armed or in the air, or the mission starts farther than maxHomeDistance from"
                + " its home (--force)");
        TABLE.put(Integer.toString(FLIGHT_FAILED), "the flight did not end as planned: the"
                + " flight controller rebooted or disarmed in the air, or came back disarmed"
                + " after a lost link");
        TABLE.put(Integer.toString(OUT_OF_MEMORY), "out of memory (exited at once, for systemd"
                + " to restart it)");
        TABLE.put(INTERRUPTED + "/143", "stopped by SIGINT/SIGTERM (logs flushed)");
    }

    private ExitCodes() {
    }

    /** Sets the exit-code list of the jar's help from the table. */
    static void describe(CommandLine command) {
        command.getCommandSpec().usageMessage().exitCodeListHeading("%nExit codes:%n")
                .exitCodeList(TABLE);
    }
}
