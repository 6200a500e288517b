package org.mbcap.mission;

import java.io.IOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Objects;

/**
 * Reports a mission file that cannot be used, with the file, the 1-based line and the reason, so
 * the message reads like a compiler error: {@code file:line: reason}.
 *
 * <p>Line 0 means the problem has no line, such as a file that cannot be opened.
 */
public final class MissionFormatException extends Exception {

    private static final int MAX_QUOTED = 40;

    private final Path file;
    private final int line;
    private final String reason;

    /**
     * Creates the exception.
     *
     * @param file the file, or a pseudo name for in-memory input
     * @param line the 1-based line, or 0 when there is none
     * @param reason what is wrong, for a person who will fix the file
     */
    public MissionFormatException(Path file, int line, String reason) {
        this(file, line, reason, null);
    }

    /** Creates the exception with the low-level {@code cause} that revealed the problem. */
    public MissionFormatException(Path file, int line, String reason, Throwable cause) {
        super(Objects.requireNonNull(file, "file") + ":" + Math.max(0, line) + ": "
                + Objects.requireNonNull(reason, "reason"), cause);
        this.file = file;
        this.line = Math.max(0, line);
        this.reason = reason;
    }

    /** Returns the file, or the pseudo name given for in-memory input. */
    public Path file() {
        return file;
    }

    /** Returns the 1-based line, or 0 when the problem has no line. */
    public int line() {
        return line;
    }

    /** Returns what is wrong, without file and line. */
    public String reason() {
        return reason;
    }

    /** Creates the exception for a file that could not be opened or read. */
    static MissionFormatException cannotRead(Path file, IOException cause) {
        return new MissionFormatException(file, 0, "cannot read file: " + describe(cause), cause);
    }

    /**
     * Quotes text found in a file for a reason, shortened so a binary file does not flood the
     * message.
     */
    static String quote(String text) {
        String shown = text.length() <= MAX_QUOTED ? text : text.substring(0, MAX_QUOTED) + "...";
        return "'" + shown + "'";
    }

    private static String describe(IOException cause) {
        // The messages of these two are only the path, which the message already starts with.
        if (cause instanceof NoSuchFileException) {
            return "no such file";
        }
        if (cause instanceof AccessDeniedException) {
            return "access denied";
        }
        if (cause instanceof FileSystemException fileSystem && fileSystem.getReason() != null) {
            return fileSystem.getReason();
        }
        return cause.getMessage() != null ? cause.getMessage() : cause.getClass().getSimpleName();
    }
}
