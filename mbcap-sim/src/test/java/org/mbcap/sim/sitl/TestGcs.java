package org.mbcap.sim.sitl;

import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.MavlinkMessage;
import io.dronefleet.mavlink.ardupilotmega.ArdupilotmegaDialect;
import java.io.IOException;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.Socket;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;

/**
 * A minimal ground station for the tests: a real TCP socket to a served copter, io.dronefleet
 * on it (sysid 255, compid 190), a reader thread that queues every message received, and raw
 * byte access for the bad-input tests.
 */
final class TestGcs implements AutoCloseable {

    static final int SYSID = 255;
    static final int COMPID = 190;

    private final Socket socket;
    private final MavlinkConnection connection;
    private final BlockingQueue<MavlinkMessage<?>> received = new LinkedBlockingQueue<>();
    private final Thread reader;

    TestGcs(int port) throws IOException {
        socket = new Socket(InetAddress.getLoopbackAddress(), port);
        socket.setTcpNoDelay(true);
        connection = MavlinkConnection.builder(socket.getInputStream(), socket.getOutputStream())
                .defaultDialect(new ArdupilotmegaDialect()).build();
        reader = new Thread(this::read, "test-gcs-" + port);
        reader.setDaemon(true);
        reader.start();
    }

    private void read() {
        try {
            while (true) {
                received.add(connection.next());
            }
        } catch (IOException e) {
            // closed
        }
    }

    void send(Object payload) throws IOException {
        connection.send2(SYSID, COMPID, payload);
    }

    void sendRaw(byte[] bytes) throws IOException {
        OutputStream out = socket.getOutputStream();
        out.write(bytes);
        out.flush();
    }

    /** Returns the next payload of {@code type} matching {@code filter}, or null on timeout. */
    <T> T next(Class<T> type, Predicate<T> filter, long timeoutMillis)
            throws InterruptedException {
        long end = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(timeoutMillis);
        while (true) {
            long left = end - System.nanoTime();
            if (left <= 0) {
                return null;
            }
            MavlinkMessage<?> m = received.poll(left, TimeUnit.NANOSECONDS);
            if (m != null && type.isInstance(m.getPayload())
                    && filter.test(type.cast(m.getPayload()))) {
                return type.cast(m.getPayload());
            }
        }
    }

    <T> T next(Class<T> type, long timeoutMillis) throws InterruptedException {
        return next(type, x -> true, timeoutMillis);
    }

    /**
     * Returns every payload received up to and including the first of {@code type}, which is
     * last; without one within the timeout, the list does not end with it.
     */
    java.util.List<Object> until(Class<?> type, long timeoutMillis) throws InterruptedException {
        java.util.List<Object> all = new java.util.ArrayList<>();
        long end = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(timeoutMillis);
        while (true) {
            long left = end - System.nanoTime();
            if (left <= 0) {
                return all;
            }
            MavlinkMessage<?> m = received.poll(left, TimeUnit.NANOSECONDS);
            if (m != null) {
                all.add(m.getPayload());
                if (type.isInstance(m.getPayload())) {
                    return all;
                }
            }
        }
    }

    /** Returns the messages received so far (and forgets them). */
    java.util.List<MavlinkMessage<?>> drain() {
        java.util.List<MavlinkMessage<?>> all = new java.util.ArrayList<>();
        received.drainTo(all);
        return all;
    }

    @Override
    public void close() throws IOException {
        socket.close();
    }
}
