package org.mbcap.sim.run;

import java.io.PrintWriter;
import java.util.Objects;
import java.util.function.LongSupplier;

/**
 * A progress report that reads well where it goes: on a terminal one live line, rewritten in
 * place; in a file or a pipe a plain line now and then ({@link #FILE_PERIOD_NANOS}, four a
 * minute), not every update glued onto one line by carriage returns. Thread-safe.
 */
public final class ProgressLine {

    /** How often a progress line goes to a file or a pipe [ns]. */
    public static final long FILE_PERIOD_NANOS = 15_000_000_000L;

    private final PrintWriter out;
    private final boolean terminal;
    private final LongSupplier clock;
    private boolean shown;
    private long lastLine = Long.MIN_VALUE;
    private String pending;

    /**
     * Reports to {@code out}, live when {@code terminal}, timing file lines by {@code clock}
     * [ns].
     */
    public ProgressLine(PrintWriter out, boolean terminal, LongSupplier clock) {
        this.out = Objects.requireNonNull(out, "out");
        this.terminal = terminal;
        this.clock = Objects.requireNonNull(clock, "clock");
    }

    /** Reports to {@code out}, live if this process has a terminal (System.console()). */
    public static ProgressLine on(PrintWriter out) {
        return new ProgressLine(out, System.console() != null, System::nanoTime);
    }

    /** Tells whether the lines are rewritten in place. */
    public boolean live() {
        return terminal;
    }

    /** Shows {@code text} as the current progress. */
    public synchronized void show(String text) {
        if (terminal) {
            out.print("\r" + text + "   ");
            shown = true;
            out.flush();
            return;
        }
        long now = clock.getAsLong();
        if (lastLine == Long.MIN_VALUE || now - lastLine >= FILE_PERIOD_NANOS) {
            out.println(text.strip());
            out.flush();
            lastLine = now;
            pending = null;
        } else {
            pending = text.strip();
        }
    }

    /**
     * Ends the progress: a live line is ended so the next output starts on a line of its own;
     * in a file the last progress not yet written is written, so the file ends with where the
     * work got to.
     */
    public synchronized void end() {
        if (terminal && shown) {
            out.println();
            shown = false;
        } else if (!terminal && pending != null) {
            out.println(pending);
            pending = null;
        }
        out.flush();
    }
}
