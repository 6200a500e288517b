package org.mbcap.uav;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;

/**
 * A JVM that runs out of memory the way a flood did to the jar (issue 23, attack 1), for
 * {@link HeapGuardTest}: {@code thread} in a plain thread (the error reaches its top), {@code
 * swallowed} in an executor's task (the error is caught and kept in a Future, as a library
 * might). {@code guard} or {@code none} says whether HeapGuard is installed. The main thread
 * then waits as the jar's main thread waits for the landing.
 */
public final class LeakMain {

    private static final List<byte[]> HOARD = new ArrayList<>();

    private LeakMain() {
    }

    /** {@code LeakMain thread|swallowed guard|none}. */
    public static void main(String[] args) throws Exception {
        if (args[1].equals("guard")) {
            HeapGuard.install(System.err);
        }
        Runnable leak = () -> {
            while (true) {
                synchronized (HOARD) {
                    HOARD.add(new byte[256 << 10]);
                }
            }
        };
        if (args[0].equals("swallowed")) {
            ExecutorService pool = Executors.newSingleThreadExecutor();
            pool.submit(leak);
        } else {
            new Thread(leak, "leak").start();
        }
        Thread.sleep(60_000);
        System.out.println("still running after 60 s");
        System.exit(0);
    }
}
