package org.mbcap.log;

import java.io.BufferedOutputStream;
import java.io.FileOutputStream;
import java.io.FilterOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;

/**
 * Writes an output under a temporary name beside it and renames it when complete (issue 23:
 * a full disk left a corrupt KMZ and a cut CSV under their final names). A reader sees the
 * old file or the whole new one, never part of one; a failed write leaves no temporary file.
 */
public final class AtomicFiles {

    /** What the temporary name adds to the final one. */
    public static final String TEMPORARY_SUFFIX = ".part";

    /** Writes the content of an output to a stream. */
    @FunctionalInterface
    public interface Content {
        /** Writes the whole output to {@code out} (buffered; closing it only flushes it). */
        void writeTo(OutputStream out) throws IOException;
    }

    /** Writes the content of a text output. */
    @FunctionalInterface
    public interface TextContent {
        /** Writes the whole output to {@code out} (UTF-8; closing it only flushes it). */
        void writeTo(Writer out) throws IOException;
    }

    private AtomicFiles() {
    }

    /** Writes text as UTF-8 to {@code file}, not durably; see {@link #write}. */
    public static void writeText(Path file, TextContent content) throws IOException {
        write(file, out -> {
            Writer w = new OutputStreamWriter(out, StandardCharsets.UTF_8);
            content.writeTo(w);
            w.flush();
        }, false);
    }

    /** Writes {@code text} as UTF-8 to {@code file}; see {@link #write}. */
    public static void writeString(Path file, String text, boolean durable) throws IOException {
        byte[] bytes = text.getBytes(StandardCharsets.UTF_8);
        write(file, out -> out.write(bytes), durable);
    }

    /**
     * Writes {@code content} to {@code file}: to {@code file.part} first, then renamed over
     * {@code file}. With {@code durable} the bytes reach the storage device before the rename
     * (for state that must survive a power cut); without it the operating system writes them
     * when it will, as for any output.
     *
     * @throws IOException if it cannot be written; {@code file} is then as it was
     */
    public static void write(Path file, Content content, boolean durable) throws IOException {
        Path part = temporary(file);
        try {
            try (FileOutputStream fos = new FileOutputStream(part.toFile());
                    BufferedOutputStream out = new BufferedOutputStream(fos, 1 << 16)) {
                // A writer that closes its stream when done (a zip, a JSON generator) only
                // flushes it: the rename comes after.
                content.writeTo(new FilterOutputStream(out) {
                    @Override
                    public void write(byte[] b, int off, int len) throws IOException {
                        out.write(b, off, len);
                    }

                    @Override
                    public void close() throws IOException {
                        out.flush();
                    }
                });
                out.flush();
                if (durable) {
                    fos.getFD().sync();
                }
            }
            try {
                Files.move(part, file, StandardCopyOption.ATOMIC_MOVE,
                        StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(part, file, StandardCopyOption.REPLACE_EXISTING);
            }
        } catch (IOException | RuntimeException e) {
            Files.deleteIfExists(part);
            throw e;
        }
    }

    /** Returns the temporary name {@code file} is written under. */
    public static Path temporary(Path file) {
        return file.resolveSibling(file.getFileName() + TEMPORARY_SUFFIX);
    }

    /**
     * Renames a stream written under {@link #temporary(Path)} to {@code file}, once it is
     * complete.
     */
    public static void commit(Path file) throws IOException {
        try {
            Files.move(temporary(file), file, StandardCopyOption.ATOMIC_MOVE,
                    StandardCopyOption.REPLACE_EXISTING);
        } catch (AtomicMoveNotSupportedException e) {
            Files.move(temporary(file), file, StandardCopyOption.REPLACE_EXISTING);
        }
    }
}
