package org.mbcap.companion;

import java.util.Arrays;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import picocli.CommandLine;

/**
 * The exit codes of mbcap-companion (style.md §6.9): one table, from which every command's help
 * is generated ({@link #describe}). A code means the same in every command; what "success" and
 * "no answer" are depends on what the command does, which the table says per kind of command.
 */
public final class ExitCodes {

    /** The command did what was asked: every UAV meant confirmed. */
    public static final int OK = 0;
    /** An internal error: a bug; the message says what happened. */
    public static final int INTERNAL = 1;
    /** The command line is wrong. */
    public static final int USAGE = 2;
    /** The fleet key file is wrong or cannot be written; the message names it. */
    public static final int BAD_INPUT = 3;
    /** The control port cannot be opened. */
    public static final int UNAVAILABLE = 4;
    /** Some UAV meant did not answer (or, for discover and status, no UAV was heard). */
    public static final int NO_ANSWER = 5;
    /** Every UAV meant answered, but some refused the command (the detail says why). */
    public static final int REFUSED = 6;
    /** Interrupted (Ctrl-C): the JVM's code for SIGINT, which no command returns itself. */
    public static final int INTERRUPTED = 130;

    /** What a command does, which says what its codes mean. */
    enum Kind {
        /** mbcap-companion without a command. */
        ROOT,
        /** setup, start, hold, resume, land, rtl, recover: a command to UAVs, acknowledged. */
        ACTION,
        /** discover, status: listens to the UAVs' status. */
        LISTEN,
        /** beacons: listens to the MBCAP beacons. */
        BEACONS,
        /** keygen: writes a fleet key file. */
        KEYGEN
    }

    /** The table: each code and what it means for each kind of command that can return it. */
    static final Map<Integer, Map<Kind, String>> TABLE = new LinkedHashMap<>();

    static {
        row(OK, "every UAV meant confirmed", "at least one UAV heard",
                "at least one beacon heard", "the key file is written", "success");
        String bug = "internal error (a bug; the message says what happened)";
        row(INTERNAL, bug, bug, bug, bug, null);
        String line = "bad command line (the message names the option)";
        row(USAGE, line, line, line, line, line + ", or no command");
        String key = "bad fleet key file (the message names it)";
        row(BAD_INPUT, key, key, null, "the file exists (without --force) or cannot be written",
                null);
        String port = "the control port cannot be opened";
        row(UNAVAILABLE, port, port, "the beacon port cannot be opened", null, null);
        row(NO_ANSWER, "some UAV meant did not answer, or none was heard", "no UAV heard",
                "no beacon heard", null, null);
        row(REFUSED, "some UAV refused the command (the detail says why)", null, null, null,
                null);
        String stopped = "interrupted by Ctrl-C";
        row(INTERRUPTED, stopped, stopped, stopped, null, null);
    }

    /** The kind of each command. */
    static final Map<String, Kind> COMMANDS = Map.ofEntries(
            Map.entry("setup", Kind.ACTION), Map.entry("start", Kind.ACTION),
            Map.entry("hold", Kind.ACTION), Map.entry("resume", Kind.ACTION),
            Map.entry("land", Kind.ACTION), Map.entry("rtl", Kind.ACTION),
            Map.entry("recover", Kind.ACTION), Map.entry("discover", Kind.LISTEN),
            Map.entry("status", Kind.LISTEN), Map.entry("beacons", Kind.BEACONS),
            Map.entry("keygen", Kind.KEYGEN));

    private ExitCodes() {
    }

    /** Sets the exit-code list of {@code root}'s and each command's help from the table. */
    static void describe(CommandLine root) {
        apply(root, Kind.ROOT);
        root.getSubcommands().forEach((name, sub) -> {
            Kind kind = COMMANDS.get(name);
            if (kind != null) {
                apply(sub, kind);
            }
        });
    }

    /** Returns the rows of the table a command of {@code kind} can return, code first. */
    static Map<String, String> rows(Kind kind) {
        Map<String, String> rows = new LinkedHashMap<>();
        TABLE.forEach((code, meanings) -> {
            String meaning = meanings.get(kind);
            if (meaning != null) {
                rows.put(Integer.toString(code), meaning);
            }
        });
        return rows;
    }

    private static void apply(CommandLine command, Kind kind) {
        command.getCommandSpec().usageMessage().exitCodeListHeading("%nExit codes:%n")
                .exitCodeList(rows(kind));
    }

    private static void row(int code, String action, String listen, String beacons,
            String keygen, String root) {
        Map<Kind, String> m = new EnumMap<>(Kind.class);
        List<String> texts = Arrays.asList(root, action, listen, beacons, keygen);
        Kind[] kinds = Kind.values();
        for (int i = 0; i < kinds.length; i++) {
            if (texts.get(i) != null) {
                m.put(kinds[i], texts.get(i));
            }
        }
        TABLE.put(code, m);
    }
}
