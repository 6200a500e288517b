package org.mbcap.uav.mavlink;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.function.Consumer;

/**
 * A MAVLink telemetry log ({@code .tlog}) as MAVProxy, Mission Planner and QGroundControl write
 * them, and MAVExplorer, UAV Log Viewer and pymavlink read them: every frame, sent or received,
 * after an 8-byte big-endian timestamp in microseconds since 1970 (UTC, the wall clock).
 * Thread-safe; a write that fails is reported once and the log stops, the link goes on.
 */
public final class Tlog implements AutoCloseable {

    private final Path file;
    private final OutputStream out;
    private final Consumer<String> log;
    private final byte[] stamp = new byte[8];
    private boolean failed;
    private long frames;

    private Tlog(Path file, OutputStream out, Consumer<String> log) {
        this.file = file;
        this.out = out;
        this.log = log;
    }

    /** Creates (or replaces) {@code file}; failures to write later go to {@code log}. */
    public static Tlog open(Path file, Consumer<String> log) throws IOException {
        Path parent = file.toAbsolutePath().getParent();
        if (parent != null) {
            Files.createDirectories(parent);
        }
        return new Tlog(file, new BufferedOutputStream(Files.newOutputStream(file)), log);
    }

    /** Returns the file. */
    public Path file() {
        return file;
    }

    /** Appends one frame, {@code len} bytes of {@code frame} from {@code off}, stamped now. */
    public synchronized void write(byte[] frame, int off, int len) {
        if (failed) {
            return;
        }
        Instant t = Instant.now();
        long micros = t.getEpochSecond() * 1_000_000L + t.getNano() / 1000;
        for (int i = 7; i >= 0; i--) {
            stamp[i] = (byte) micros;
            micros >>>= 8;
        }
        try {
            out.write(stamp);
            out.write(frame, off, len);
            out.flush();
            frames++;
        } catch (IOException e) {
            failed = true;
            log.accept("cannot write " + file + ": " + e.getMessage()
                    + "; the telemetry log stops here");
        }
    }

    /** Returns how many frames were written. */
    public synchronized long frames() {
        return frames;
    }

    /** Wraps {@code link}'s output so that every frame written to it is logged too. */
    public OutputStream tee(OutputStream link) {
        return new OutputStream() {
            @Override
            public void write(int b) throws IOException {
                link.write(b);
                Tlog.this.write(new byte[] {(byte) b}, 0, 1);
            }

            @Override
            public void write(byte[] b, int off, int len) throws IOException {
                link.write(b, off, len);
                // MavlinkConnection writes each frame whole, in one call.
                Tlog.this.write(b, off, len);
            }

            @Override
            public void flush() throws IOException {
                link.flush();
            }

            @Override
            public void close() throws IOException {
                link.close();
            }
        };
    }

    @Override
    public synchronized void close() {
        try {
            out.close();
        } catch (IOException e) {
            if (!failed) {
                log.accept("cannot close " + file + ": " + e.getMessage());
            }
        }
        failed = true;
    }
}
