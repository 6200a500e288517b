package org.mbcap.uav;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.function.Consumer;

/**
 * Whether a flight's files are being written (issue 23: a full, read-only or vanished log
 * folder must never blind the protocol). Each file reports its failure here once, and its
 * recovery once; in between the flight goes on and the file retries. The deployment prints
 * the reports (console and stderr) and its status tells the companion while any file fails.
 * Thread-safe.
 */
final class LogHealth {

    private final Consumer<String> report;
    /** The files failing now, with why. */
    private final Map<String, String> failing = new LinkedHashMap<>();
    private volatile boolean anyFailing;

    /** Reports failures and recoveries, one line each, to {@code report}. */
    LogHealth(Consumer<String> report) {
        this.report = report;
    }

    /** Records that {@code what} cannot be written because of {@code why}; reports it once. */
    void failed(String what, String why) {
        String line;
        synchronized (this) {
            if (failing.containsKey(what)) {
                return;
            }
            failing.put(what, why);
            anyFailing = true;
            line = "warning: cannot write " + what + ": " + why + "; the protocol goes on "
                    + "and the file is retried every " + LogFile.RETRY_SECONDS + " s";
        }
        report.accept(line);
    }

    /**
     * Records that {@code what} is written again after {@code lost} lines were lost (-1: a
     * file rewritten whole, which loses no lines).
     */
    void recovered(String what, long lost, String note) {
        String line;
        synchronized (this) {
            if (failing.remove(what) == null) {
                return;
            }
            anyFailing = !failing.isEmpty();
            line = what + " is written again" + (lost < 0 ? "" : "; " + lost + " line"
                    + (lost == 1 ? "" : "s") + " lost") + (note.isEmpty() ? "" : " (" + note
                    + ")");
        }
        report.accept(line);
    }

    /** Tells whether any file fails now. */
    boolean failing() {
        return anyFailing;
    }

    /** Returns the files failing now, with why. */
    synchronized Map<String, String> failures() {
        return Map.copyOf(failing);
    }
}
