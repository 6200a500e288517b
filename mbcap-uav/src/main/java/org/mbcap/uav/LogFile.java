package org.mbcap.uav;

import java.io.Closeable;
import java.io.IOException;
import java.io.RandomAccessFile;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;

/**
 * One append-only file of a flight's logs ({@code events.jsonl}, {@code path.csv}) that never
 * throws and never blocks the caller on a failure: a full disk, a read-only or vanished folder
 * is reported once to {@link LogHealth}, the lines meanwhile are counted as lost, and every
 * {@link #RETRY_SECONDS} the file is opened again where its last whole line ended (a line cut
 * by the failure is cut off), or made again with its header if it vanished. Writes go through
 * a {@link RandomAccessFile}, which an interrupt does not close (a FileChannel closes itself
 * for every thread when one thread is interrupted in it: issue 23, attack 9). Thread-safe.
 */
final class LogFile implements Closeable {

    /** How often a failed file is tried again [s]. */
    static final int RETRY_SECONDS = 5;

    private final Path file;
    private final String name;
    private final byte[] header;
    private final LogHealth health;
    private final long retryNanos;
    private RandomAccessFile out;
    /** Bytes of whole lines written to the file. */
    private long length;
    private long lost;
    private long retryAt;
    private boolean everOpened;
    private boolean closed;

    private LogFile(Path file, byte[] header, LogHealth health, long retryNanos) {
        this.file = file;
        this.name = file.toString();
        this.header = header.clone();
        this.health = health;
        this.retryNanos = retryNanos;
    }

    /**
     * Starts {@code file} afresh with {@code header} (may be empty), creating its folder;
     * on failure it is reported and retried, never thrown.
     */
    static LogFile create(Path file, byte[] header, LogHealth health) {
        return create(file, header, health, TimeUnit.SECONDS.toNanos(RETRY_SECONDS));
    }

    /** As above, retrying a failed file every {@code retryNanos} (tests wait less). */
    static LogFile create(Path file, byte[] header, LogHealth health, long retryNanos) {
        LogFile f = new LogFile(file, header, health, retryNanos);
        synchronized (f) {
            f.open(true);
        }
        return f;
    }

    /** Appends {@code line} (whole lines, ending in a newline), or counts it lost. */
    synchronized void append(byte[] line) {
        if (closed) {
            return;
        }
        if (out == null && (System.nanoTime() < retryAt || !open(false))) {
            lost++;
            return;
        }
        try {
            out.write(line);
            length += line.length;
        } catch (IOException e) {
            lost++;
            fail(e);
        }
    }

    /**
     * Forces the lines to the storage device; notices a file that vanished (its folder
     * removed) and makes it again at the next retry.
     */
    synchronized void sync() {
        if (closed) {
            return;
        }
        if (out == null) {
            if (System.nanoTime() >= retryAt) {
                open(false);
            }
            return;
        }
        try {
            if (!Files.exists(file)) {
                throw new NoSuchFileException(name, null, "the file or its folder vanished");
            }
            out.getFD().sync();
        } catch (IOException e) {
            fail(e);
        }
    }

    /** Returns the lines lost to failures so far. */
    synchronized long lost() {
        return lost;
    }

    /** Syncs and closes the file; never throws. */
    @Override
    public synchronized void close() {
        if (closed) {
            return;
        }
        sync();
        closed = true;
        closeQuietly();
    }

    /** Opens the file: afresh, or after a failure where its last whole line ended. */
    private boolean open(boolean fresh) {
        try {
            Path parent = file.toAbsolutePath().getParent();
            boolean vanished = everOpened && !Files.exists(file);
            if (parent != null) {
                Files.createDirectories(parent);
            }
            RandomAccessFile f = new RandomAccessFile(file.toFile(), "rw");
            try {
                if (fresh || !everOpened || vanished || f.length() < length) {
                    f.setLength(0);
                    f.write(header);
                    length = header.length;
                } else {
                    f.setLength(length);  // a line the failure cut is cut off
                }
                f.seek(length);
            } catch (IOException e) {
                f.close();
                throw e;
            }
            out = f;
            everOpened = true;
            if (!fresh) {
                health.recovered(name, lost, vanished ? "it vanished and was made again; "
                        + "what it held before is gone" : "");
            }
            return true;
        } catch (IOException | SecurityException e) {
            fail(e);
            return false;
        }
    }

    private void fail(Exception e) {
        closeQuietly();
        retryAt = System.nanoTime() + retryNanos;
        health.failed(name, describe(e));
    }

    private void closeQuietly() {
        if (out != null) {
            try {
                out.close();
            } catch (IOException ignored) {
                // It failed already; the next retry opens it again.
            }
            out = null;
        }
    }

    /** One line about an I/O failure: "No space left on device", "Read-only file system"... */
    static String describe(Exception e) {
        String m = e.getMessage();
        if (e instanceof NoSuchFileException n && n.getReason() != null) {
            return n.getReason();
        }
        if (m == null || m.isBlank()) {
            return e.getClass().getSimpleName();
        }
        // RandomAccessFile says "<path> (Read-only file system)": keep the reason.
        int open = m.lastIndexOf(" (");
        return open >= 0 && m.endsWith(")") ? m.substring(open + 2, m.length() - 1) : m;
    }
}
