package org.mbcap.protocol;

import java.util.concurrent.atomic.AtomicLong;

/**
 * Deliberate violations of {@code ArchitectureTest.protocolUsesNoConcurrency}, one per nested
 * class: test code only, so the rule over the main classes never sees them, while
 * {@code ProtocolConcurrencyTest} shows the rule failing on each.
 */
public final class ConcurrencyFixtures {

    private ConcurrencyFixtures() {
    }

    /** A synchronized block: only a monitorenter in the byte code. */
    public static final class Block {
        private final Object lock = new Object();
        private int n;

        /** Counts under a lock. */
        public void count() {
            synchronized (lock) {
                n++;
            }
        }
    }

    /** A synchronized method. */
    public static final class Method {
        private int n;

        /** Counts under this object's lock. */
        public synchronized void count() {
            n++;
        }
    }

    /** An atomic from java.util.concurrent. */
    public static final class Atomic {
        private final AtomicLong n = new AtomicLong();

        /** Counts atomically. */
        public void count() {
            n.incrementAndGet();
        }
    }

    /** A volatile field. */
    public static final class Volatile {
        private volatile long n;

        /** Publishes a value. */
        public void set(long v) {
            n = v;
        }
    }

    /** A thread of its own. */
    public static final class Threaded {
        /** Starts a thread. */
        public void start() {
            new Thread("fixture").start();
        }
    }
}
