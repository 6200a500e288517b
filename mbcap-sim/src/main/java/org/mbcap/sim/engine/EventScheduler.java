package org.mbcap.sim.engine;

import java.util.PriorityQueue;
import org.mbcap.runtime.Clock;

/**
 * A discrete-event scheduler and the virtual clock of a fast-time run (ARCHITECTURE.md, "Two
 * runners"): events run in order of time, then {@link Phase}, then insertion, so a run with a
 * given seed is reproducible to the bit. The clock jumps from event to event.
 *
 * <p>Single-threaded: schedule and run from one thread.
 */
public final class EventScheduler implements Clock {

    /** Work done at an instant; {@code now} is the scheduler's time [ns]. */
    @FunctionalInterface
    public interface Task {
        /** Runs the work due at {@code now}. */
        void run(long now);
    }

    private static final class Event implements Cancellable {
        long time;
        final int phase;
        long seq;
        final Task task;
        final long period;
        boolean cancelled;

        Event(long time, Phase phase, long seq, Task task, long period) {
            this.time = time;
            this.phase = phase.ordinal();
            this.seq = seq;
            this.task = task;
            this.period = period;
        }

        @Override
        public void cancel() {
            cancelled = true;
        }
    }

    private final PriorityQueue<Event> queue = new PriorityQueue<>(1024, (a, b) -> {
        int c = Long.compare(a.time, b.time);
        if (c != 0) {
            return c;
        }
        c = Integer.compare(a.phase, b.phase);
        return c != 0 ? c : Long.compare(a.seq, b.seq);
    });
    private long now;
    private long nextSeq;
    private long executed;
    private boolean stopped;

    /** Creates a scheduler whose clock reads {@code startNanos}. */
    public EventScheduler(long startNanos) {
        this.now = startNanos;
    }

    @Override
    public long nanoTime() {
        return now;
    }

    /** Returns the current virtual time [ns]. */
    public long now() {
        return now;
    }

    /** Returns how many events have run. */
    public long executed() {
        return executed;
    }

    /** Returns how many events wait (cancelled ones included until they come up). */
    public int pending() {
        return queue.size();
    }

    /** Schedules {@code task} once at {@code time} (not before now) in {@code phase}. */
    public Cancellable at(long time, Phase phase, Task task) {
        return schedule(time, phase, task, 0);
    }

    /** Schedules {@code task} once, {@code delay} ns from now, in {@code phase}. */
    public Cancellable after(long delay, Phase phase, Task task) {
        return schedule(now + delay, phase, task, 0);
    }

    /**
     * Schedules {@code task} at {@code first} and then every {@code period} ns (fixed rate),
     * in {@code phase}, until cancelled.
     */
    public Cancellable every(long first, long period, Phase phase, Task task) {
        if (period <= 0) {
            throw new IllegalArgumentException("period must be > 0 ns: " + period);
        }
        return schedule(first, phase, task, period);
    }

    private Event schedule(long time, Phase phase, Task task, long period) {
        if (time < now) {
            throw new IllegalArgumentException("cannot schedule in the past: " + time + " < "
                    + now);
        }
        Event e = new Event(time, phase, nextSeq++, task, period);
        queue.add(e);
        return e;
    }

    /**
     * Runs every event due up to and including {@code endTime}, then sets the clock to
     * {@code endTime} (unless {@link #stop()} was called, which leaves it at the last event).
     */
    public void runUntil(long endTime) {
        stopped = false;
        while (!stopped) {
            Event e = queue.peek();
            if (e == null || e.time > endTime) {
                now = Math.max(now, endTime);
                return;
            }
            queue.poll();
            if (e.cancelled) {
                continue;
            }
            now = e.time;
            executed++;
            e.task.run(now);
            if (e.period > 0 && !e.cancelled) {
                e.time += e.period;
                e.seq = nextSeq++;
                queue.add(e);
            }
        }
    }

    /** Makes {@link #runUntil} return after the event now running. */
    public void stop() {
        stopped = true;
    }
}
