package org.mbcap.log;

/**
 * Makes java.util.logging, where {@code System.Logger} goes, print one line a record
 * ("08:15:02 INFO org.mbcap.control.ControlAgent: UAV 1: ...") instead of its default two, so
 * log lines read and grep like the rest of the output. On a terminal each line first clears the
 * line it starts on, where a live progress line may stand. A format given with
 * {@code -Djava.util.logging.SimpleFormatter.format} is kept.
 */
public final class OneLineLogs {

    /** The property SimpleFormatter reads its format from. */
    public static final String PROPERTY = "java.util.logging.SimpleFormatter.format";
    /** Time, level, logger, message, and the stack trace if any. */
    public static final String FORMAT = "%1$tT %4$s %3$s: %5$s%6$s%n";
    /** Carriage return and "erase to end of line": takes a live progress line away. */
    private static final String CLEAR_LINE = "\r\u001b[K";

    private OneLineLogs() {
    }

    /** Sets the one-line format unless one is set; call before the first log record. */
    public static void install() {
        if (System.getProperty(PROPERTY) == null) {
            System.setProperty(PROPERTY, (System.console() != null ? CLEAR_LINE : "") + FORMAT);
        }
    }
}
