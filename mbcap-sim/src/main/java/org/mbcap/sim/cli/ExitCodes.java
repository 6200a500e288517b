package org.mbcap.sim.cli;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import picocli.CommandLine;

/**
 * The exit codes of mbcap-sim (style.md §6.9): one table, from which every command's help is
 * generated ({@link #describe}), each command listing the rows it can return.
 */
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

    /** Every code and what it means, in order. */
    static final Map<Integer, String> TABLE = table(
            OK, "success",
            INTERNAL, "internal error (a bug; the message says what happened)",
            USAGE, "bad command line (the message names the option)",
            BAD_INPUT, "bad scenario, mission, fleet key or parameter file (the message names"
                    + " the file and the line)",
            UNAVAILABLE, "unavailable: a port, a copter link, a SITL binary or an output"
                    + " cannot be used (the message says which)",
            CHECK_FAILED, "a check failed (robustness: see robustness.md; safety: a target of"
                    + " MBCAP-e+ missed, see safety.md; paper, sweep, merge: a study's check;"
                    + " copter-test: a row off)",
            UAV_NOT_FLOWN, "over MAVLink, some UAV could not fly (its autopilot not ready or not"
                    + " armed within --startup-timeout, a failed upload, its autopilot lost or"
                    + " rebooted in flight); the summary names it",
            INCOMPLETE, "a study's records are incomplete or in the way: runs missing or failed,"
                    + " or records of another build or another study in the folder",
            INTERRUPTED, "interrupted by Ctrl-C or SIGTERM (the outputs so far are written)");

    /** The codes each command can return; "" is mbcap-sim itself, which flies the demo. */
    static final Map<String, List<Integer>> COMMANDS = Map.ofEntries(
            Map.entry("", List.of(OK, INTERNAL, USAGE, BAD_INPUT, UNAVAILABLE, CHECK_FAILED,
                    UAV_NOT_FLOWN, INCOMPLETE, INTERRUPTED)),
            Map.entry("run", List.of(OK, INTERNAL, USAGE, BAD_INPUT, UNAVAILABLE, UAV_NOT_FLOWN,
                    INTERRUPTED)),
            Map.entry("paper", List.of(OK, INTERNAL, USAGE, UNAVAILABLE, CHECK_FAILED,
                    INCOMPLETE)),
            Map.entry("brake-test", List.of(OK, INTERNAL, USAGE, UNAVAILABLE)),
            Map.entry("copter-test", List.of(OK, INTERNAL, USAGE, CHECK_FAILED)),
            Map.entry("bench", List.of(OK, INTERNAL, USAGE, UNAVAILABLE, INTERRUPTED)),
            Map.entry("robustness", List.of(OK, INTERNAL, USAGE, UNAVAILABLE, CHECK_FAILED,
                    INCOMPLETE)),
            Map.entry("safety", List.of(OK, INTERNAL, USAGE, UNAVAILABLE, CHECK_FAILED,
                    INCOMPLETE)),
            Map.entry("sweep", List.of(OK, INTERNAL, USAGE, BAD_INPUT, CHECK_FAILED,
                    INCOMPLETE)),
            Map.entry("merge", List.of(OK, INTERNAL, USAGE, BAD_INPUT, CHECK_FAILED,
                    INCOMPLETE)),
            Map.entry("status", List.of(OK, INTERNAL, USAGE, BAD_INPUT, INCOMPLETE)),
            Map.entry("sitl", List.of(OK, INTERNAL, USAGE, BAD_INPUT, UNAVAILABLE,
                    INTERRUPTED)));

    private ExitCodes() {
    }

    /** Sets the exit-code list of {@code root}'s and each command's help from the table. */
    static void describe(CommandLine root) {
        apply(root, COMMANDS.get(""));
        root.getSubcommands().forEach((name, sub) -> {
            List<Integer> codes = COMMANDS.get(name);
            if (codes != null) {
                apply(sub, codes);
            }
        });
    }

    private static void apply(CommandLine command, List<Integer> codes) {
        Map<String, String> rows = new LinkedHashMap<>();
        for (int code : codes) {
            // picocli formats help text: a bare % must be doubled.
            rows.put(Integer.toString(code), TABLE.get(code).replace("%", "%%"));
        }
        command.getCommandSpec().usageMessage().exitCodeListHeading("%nExit codes:%n")
                .exitCodeList(rows);
    }

    private static Map<Integer, String> table(Object... rows) {
        Map<Integer, String> t = new LinkedHashMap<>();
        for (int i = 0; i < rows.length; i += 2) {
            t.put((Integer) rows[i], (String) rows[i + 1]);
        }
        return t;
    }
}
