package org.mbcap.runtime;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ThreadLocalRandom;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.LongConsumer;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.net.DatagramSource;

/**
 * Runs one {@link UavNode} on three named platform threads, as the paper's implementation
 * does (§4.1): {@code uav-<id>-beaconing} and {@code uav-<id>-detector} at fixed rates on
 * {@code clock}, and {@code uav-<id>-listener} blocked on {@code source}. A task that throws
 * is counted and logged, and its thread goes on. The node serialises what its threads hand
 * it, with the copter's telemetry and the control agent's commands. Used by the deployment jar
 * and by real-time simulation.
 */
public final class ThreadedRunner implements AutoCloseable {

    private static final System.Logger LOG = System.getLogger(ThreadedRunner.class.getName());

    private final UavNode node;
    private final Clock clock;
    private final DatagramSource source;
    private final List<Thread> threads = new ArrayList<>();
    private final AtomicLong taskFailures = new AtomicLong();
    private volatile boolean running;

    /** Prepares the threads of {@code node}; {@link #start()} starts them. */
    public ThreadedRunner(UavNode node, Clock clock, DatagramSource source) {
        this.node = node;
        this.clock = clock;
        this.source = source;
    }

    /** Starts the three threads. */
    public synchronized void start() {
        if (running) {
            throw new IllegalStateException("already started");
        }
        running = true;
        String prefix = "uav-" + node.id() + "-";
        threads.add(start(prefix + "beaconing", () -> periodic(
                node.params().beaconPeriodNanos(), node.params().beaconJitterNanos(),
                node::stepBeaconing)));
        threads.add(start(prefix + "listener", this::listen));
        threads.add(start(prefix + "detector", () -> periodic(
                node.params().riskCheckPeriodNanos(), 0, node::stepDetector)));
    }

    /** Returns the names of the running threads. */
    public synchronized List<String> threadNames() {
        return threads.stream().map(Thread::getName).toList();
    }

    /** Returns how many task runs threw (each was logged). */
    public long taskFailures() {
        return taskFailures.get();
    }

    /**
     * Stops the periodic threads and waits for them; the listener ends when its source is
     * closed (close the radio after this).
     */
    @Override
    public synchronized void close() {
        running = false;
        for (Thread t : threads) {
            if (!t.getName().endsWith("listener")) {
                t.interrupt();
            }
        }
        try {
            for (Thread t : threads) {
                if (!t.getName().endsWith("listener")) {
                    t.join(TimeUnit.SECONDS.toMillis(5));
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private Thread start(String name, Runnable body) {
        Thread t = new Thread(body, name);
        t.setDaemon(true);
        t.start();
        return t;
    }

    /**
     * Runs {@code task} at a fixed rate: the next run is due one period after the last one,
     * moved by a uniform draw within ±{@code jitterNanos} (MBCAP-e+'s beacon jitter; 0: none).
     */
    private void periodic(long periodNanos, long jitterNanos, LongConsumer task) {
        long next = clock.nanoTime();
        while (running) {
            long now = clock.nanoTime();
            long wait = next - now;
            if (wait > 0) {
                try {
                    TimeUnit.NANOSECONDS.sleep(Math.max(1, clock.wallNanos(wait)));
                } catch (InterruptedException e) {
                    return;
                }
                continue;
            }
            runSafely(task, clock.nanoTime());
            next += periodNanos;
            if (jitterNanos > 0) {
                next += ThreadLocalRandom.current().nextLong(-jitterNanos, jitterNanos + 1);
            }
            if (clock.nanoTime() - next > periodNanos) {
                next = clock.nanoTime();  // overrun: skip missed periods instead of bursting
            }
        }
    }

    private void listen() {
        byte[] buffer = new byte[BeaconCodec.MAX_DATAGRAM_BYTES + 1];
        while (running) {
            int length;
            try {
                length = source.receive(buffer);
            } catch (IOException e) {
                if (running) {
                    LOG.log(System.Logger.Level.WARNING, "UAV " + node.id()
                            + " listener stopped: " + e.getMessage());
                }
                return;
            }
            int len = length;
            runSafely(now -> node.onDatagram(buffer, 0, Math.min(len, buffer.length), now),
                    clock.nanoTime());
        }
    }

    private void runSafely(LongConsumer task, long now) {
        try {
            task.accept(now);
        } catch (RuntimeException e) {
            taskFailures.incrementAndGet();
            LOG.log(System.Logger.Level.ERROR, "UAV " + node.id() + " task failed on "
                    + Thread.currentThread().getName(), e);
        }
    }
}
