package org.mbcap.companion;

/** The exit codes of mbcap-companion (style.md §6.9), listed in each command's help. */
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
    /** Interrupted (Ctrl-C). */
    public static final int INTERRUPTED = 130;

    /** The exit code list every command's help shows. */
    static final String[] LIST = {"0:success (every UAV meant confirmed)", "1:internal error",
        "2:bad command line", "3:bad fleet key file", "4:the control port cannot be opened",
        "5:some UAV did not answer (discover/status: none heard)",
        "6:some UAV refused the command", "130:interrupted"};

    private ExitCodes() {
    }
}
