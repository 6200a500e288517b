package org.mbcap.sim.run;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.concurrent.atomic.AtomicLongArray;
import java.util.concurrent.locks.LockSupport;
import org.mbcap.sim.engine.EventScheduler;
import org.mbcap.sim.radio.FrameReceivers;

/**
 * A second thread for a fast-time run (docs/performance.md, "Two threads"): it runs the work
 * the scheduler's thread posts, one job after another in the order posted, while the
 * scheduler's thread goes on with the events that follow.
 *
 * <p>The run stays the same to the bit because the owner posts only work whose state no
 * other event touches until it waits: what a job reads and writes belongs to the jobs, and
 * before an event that reads or writes it the owner calls {@link #awaitDone} or {@link
 * #awaitAll}. Which events those are is {@link Simulation}'s business; this class only keeps
 * the order and publishes each job's writes to the waiter (a release store of the done count
 * after every job, an acquire load when waiting; likewise for posted jobs).
 *
 * <p>One producer (the scheduler's thread), one consumer (the worker), a fixed ring of
 * reusable slots: posting allocates nothing. Idle, the worker spins a while, since in a run
 * the next job is usually microseconds away, then sleeps 200 us at a time
 * until the owner posts (and unparks it); it exits on {@link #close}. A job that throws stops the
 * worker, and the owner's next call rethrows it.
 */
final class NodeWorker implements AutoCloseable {

    private static final int CAPACITY = 1 << 13;
    private static final int MASK = CAPACITY - 1;
    /** Indices into {@link #counters}, a cache line apart. */
    private static final int POSTED = 8;
    private static final int IDLE = 16;
    private static final int DONE = 24;
    private static final int AWAITED = 40;
    /** Spins before a wait sleeps (about 20 us), and the longest sleep before a re-check. */
    private static final int SPIN_ROUNDS = 200;
    private static final long PARK_NANOS = 200_000;
    private static final ThreadMXBean CPU = ManagementFactory.getThreadMXBean();

    // The ring, as parallel arrays rather than slot objects: consecutive jobs' references lie
    // side by side, so the collector's write barrier dirties a card per ~128 jobs, not per job.
    // A job is a scheduler task at a time, or a frame for its receivers.
    private final EventScheduler.Task[] tasks = new EventScheduler.Task[CAPACITY];
    private final long[] times = new long[CAPACITY];
    private final FrameReceivers[] frameSinks = new FrameReceivers[CAPACITY];
    private final byte[][] frames = new byte[CAPACITY][];
    private final long[] senders = new long[CAPACITY];
    private final int[] lengths = new int[CAPACITY];
    private final int[][] receivers = new int[CAPACITY][];
    private final int[] counts = new int[CAPACITY];
    private final AtomicLongArray counters = new AtomicLongArray(48);
    private final Thread owner = Thread.currentThread();
    private final Thread thread;
    private volatile boolean closing;
    private volatile Throwable failure;
    private volatile long cpuNanos;
    /** The owner's count of jobs posted, and its last look at the worker's done count. */
    private long posted;
    private long seenDone;

    /** Starts the worker thread, named {@code name}. */
    NodeWorker(String name) {
        for (int i = 0; i < CAPACITY; i++) {
            receivers[i] = new int[16];
        }
        thread = new Thread(this::work, name);
        thread.setDaemon(true);
        thread.start();
    }

    /** Posts {@code task} to run at scheduler time {@code time}; returns its job number. */
    long post(EventScheduler.Task task, long time) {
        int i = claim();
        tasks[i] = task;
        times[i] = time;
        frameSinks[i] = null;
        frames[i] = null;
        return publish();
    }

    /**
     * Posts the frame {@code data} of {@code length} bytes from {@code fromId}, ended at
     * {@code now}, for {@code sink} to take at a copy of the first {@code count} of {@code
     * to} (the caller may reuse its array at once; the frame's own is not copied). Returns
     * the job number.
     */
    long post(FrameReceivers sink, long fromId, byte[] data, int length, long now, int[] to,
            int count) {
        int i = claim();
        tasks[i] = null;
        frameSinks[i] = sink;
        frames[i] = data;
        senders[i] = fromId;
        lengths[i] = length;
        times[i] = now;
        if (receivers[i].length < count) {
            receivers[i] = new int[Math.max(count, 2 * receivers[i].length)];
        }
        System.arraycopy(to, 0, receivers[i], 0, count);
        counts[i] = count;
        return publish();
    }

    /** Tells whether the caller is the worker thread. */
    boolean isCurrentThread() {
        return Thread.currentThread() == thread;
    }

    /** Returns the number of the last job posted (0 before any). */
    long posted() {
        return posted;
    }

    /** Waits until job {@code job} and every job before it have run. */
    void awaitDone(long job) {
        if (seenDone >= job) {
            return;
        }
        seenDone = counters.get(DONE);
        for (int round = 0; seenDone < job; round++) {
            checkFailure();
            if (round < SPIN_ROUNDS) {
                Thread.onSpinWait();
            } else {
                // Asleep, the owner leaves its core to the worker, the collector or the JIT,
                // and the scheduler wakes it promptly: spinning on two cores shared with
                // them kept the worker off its core for milliseconds at a time.
                counters.set(AWAITED, job);
                seenDone = counters.get(DONE);
                if (seenDone < job) {
                    LockSupport.parkNanos(PARK_NANOS);
                }
                counters.set(AWAITED, 0);
            }
            seenDone = counters.get(DONE);
        }
    }

    /** Waits until every job posted so far has run. */
    void awaitAll() {
        awaitDone(posted);
        checkFailure();
    }

    /** Returns the CPU time the worker thread used, once it has been closed [ns]. */
    long cpuNanos() {
        return cpuNanos;
    }

    /** Runs what is posted, then stops the thread and waits for it. */
    @Override
    public void close() {
        if (failure == null) {
            awaitDone(posted);
        }
        closing = true;
        LockSupport.unpark(thread);
        try {
            thread.join();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private int claim() {
        if (posted - seenDone >= CAPACITY) {
            seenDone = counters.get(DONE);
            while (posted - seenDone >= CAPACITY) {
                checkFailure();
                Thread.onSpinWait();
                seenDone = counters.get(DONE);
            }
        }
        return (int) posted & MASK;
    }

    private long publish() {
        posted++;
        counters.set(POSTED, posted);
        if (counters.get(IDLE) != 0) {
            LockSupport.unpark(thread);
        }
        return posted;
    }

    private void checkFailure() {
        Throwable t = failure;
        if (t instanceof RuntimeException r) {
            throw r;
        }
        if (t instanceof Error e) {
            throw e;
        }
        if (t != null) {
            throw new IllegalStateException("the node worker failed", t);
        }
    }

    private void work() {
        long next = 0;
        int idle = 0;
        try {
            while (true) {
                long available = counters.get(POSTED);
                if (next == available) {
                    if (closing && counters.get(POSTED) == next) {
                        return;
                    }
                    if (++idle < SPIN_ROUNDS) {
                        Thread.onSpinWait();
                    } else {
                        counters.set(IDLE, 1);
                        if (counters.get(POSTED) == next && !closing) {
                            LockSupport.parkNanos(PARK_NANOS);
                        }
                        counters.set(IDLE, 0);
                    }
                    continue;
                }
                idle = 0;
                while (next < available) {
                    int i = (int) next & MASK;
                    FrameReceivers f = frameSinks[i];
                    if (f != null) {
                        f.received(senders[i], frames[i], lengths[i], times[i], receivers[i],
                                counts[i]);
                    } else {
                        tasks[i].run(times[i]);
                    }
                    next++;
                    counters.lazySet(DONE, next);
                    long awaited = counters.get(AWAITED);
                    if (awaited != 0 && next >= awaited) {
                        LockSupport.unpark(owner);
                    }
                }
            }
        } catch (Throwable t) {
            failure = t;
            LockSupport.unpark(owner);
        } finally {
            cpuNanos = CPU.isCurrentThreadCpuTimeSupported() ? CPU.getCurrentThreadCpuTime() : 0;
        }
    }
}
