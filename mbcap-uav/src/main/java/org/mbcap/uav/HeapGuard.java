package org.mbcap.uav;

import java.io.FileDescriptor;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryNotificationInfo;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.charset.StandardCharsets;
import javax.management.NotificationEmitter;

/**
 * Makes a jar that runs out of memory exit at once with its own code ({@link
 * ExitCodes#OUT_OF_MEMORY}), for systemd to restart it, instead of flying on with dead
 * protocol threads and ignoring SIGTERM (issue 23, attack 1). Two ways in, because one alone
 * misses cases: an OutOfMemoryError (any VirtualMachineError) that reaches a thread's top
 * (every thread of the jar lets Errors through), and the heap still over {@link #THRESHOLD} of
 * its maximum after a collection, which also catches an error some library caught and
 * swallowed (the jar's bounded tables hold at most about 20 MB of a 64 MB heap; G1 ran out
 * at 75 % of a small heap in the measurements of HeapGuardTest, so the uncaught error is the
 * first way in). {@code -XX:+ExitOnOutOfMemoryError} is not used: it exits with 3, the code of a
 * bad input file. The exit is {@link Runtime#halt}: no shutdown hook, no allocation.
 */
final class HeapGuard {

    /** The share of the heap still in use after a collection that counts as exhausted. */
    static final double THRESHOLD = 0.8;

    /** Freed first thing when the heap is gone, so the little the exit needs is there. */
    private static final int BALLAST_BYTES = 2 << 20;

    private static volatile byte[] message = new byte[0];
    private static volatile OutputStream err = OutputStream.nullOutputStream();
    private static volatile byte[] ballast;
    private static Runtime runtime;
    private static Thread.UncaughtExceptionHandler previous;

    private HeapGuard() {
    }

    /**
     * Installs both ways in for this JVM, reporting on {@code stderr}. Everything the exit
     * needs is made here: when the heap is gone even a message cannot be built, and a handler
     * that allocates throws the OutOfMemoryError again (which is how the jar hung).
     */
    static void install(PrintStream stderr) {
        stderr.flush();
        err = stderr == System.err ? new FileOutputStream(FileDescriptor.err) : stderr;
        runtime = Runtime.getRuntime();
        ballast = new byte[BALLAST_BYTES];
        // Runtime.halt initialises java.lang.Shutdown on first use, which allocates: have
        // that done now (adding a hook initialises it), not when nothing can be allocated.
        Thread probe = new Thread(() -> { }, "heap-guard-probe");
        runtime.addShutdownHook(probe);
        runtime.removeShutdownHook(probe);
        // Made now: when the heap is gone there is no memory left to build a message.
        message = ("mbcap-uav: out of memory: exiting with code " + ExitCodes.OUT_OF_MEMORY
                + " (a bug or an attack: see docs/security.md)\n")
                .getBytes(StandardCharsets.UTF_8);
        previous = Thread.getDefaultUncaughtExceptionHandler();
        Thread.setDefaultUncaughtExceptionHandler(HeapGuard::onUncaught);
        boolean watched = false;
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            long max = pool.getUsage().getMax();
            if (pool.getType() == MemoryType.HEAP && pool.isCollectionUsageThresholdSupported()
                    && max > 0) {
                pool.setCollectionUsageThreshold((long) (max * THRESHOLD));
                watched = true;
            }
        }
        if (watched) {
            ((NotificationEmitter) ManagementFactory.getMemoryMXBean()).addNotificationListener(
                    (n, handback) -> {
                        if (MemoryNotificationInfo.MEMORY_COLLECTION_THRESHOLD_EXCEEDED
                                .equals(n.getType())) {
                            exit();
                        }
                    }, null, null);
        }
    }

    /**
     * A thread's uncaught error: out of memory exits. The reserve is freed first: even an
     * {@code instanceof} may allocate the first time it runs, and with the heap gone that
     * throws the error again, from the handler, and the JVM lives on (measured on JDK 17).
     */
    private static void onUncaught(Thread t, Throwable e) {
        ballast = null;  // not even kept in a local: the collector must be able to free it
        if (e instanceof VirtualMachineError) {
            exit();
        }
        ballast = new byte[BALLAST_BYTES];
        if (previous != null) {
            previous.uncaughtException(t, e);
        } else {
            System.err.println("mbcap-uav: thread " + t.getName() + " failed: " + e);
        }
    }

    /** Says so in one line and halts with {@link ExitCodes#OUT_OF_MEMORY}. */
    static void exit() {
        ballast = null;
        try {
            err.write(message, 0, message.length);
            err.flush();
        } catch (IOException | RuntimeException | Error ignored) {
            // Halt anyway: the exit code says it.
        } finally {
            runtime.halt(ExitCodes.OUT_OF_MEMORY);
        }
    }
}
