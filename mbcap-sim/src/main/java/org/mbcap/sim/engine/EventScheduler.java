package org.mbcap.sim.engine;

import java.util.Arrays;
import org.mbcap.runtime.Clock;

/**
 * A discrete-event scheduler and the virtual clock of a fast-time run (ARCHITECTURE.md, "Two
 * runners"): events run in order of time, then {@link Phase}, then insertion, so a run with a
 * given seed is reproducible to the bit. The clock jumps from event to event.
 *
 * <p>The queue is a binary heap over parallel primitive arrays: each slot holds the event's
 * time and one long packing its phase above its insertion number, so ordering two events
 * reads two arrays and never the event objects. The heap holds int handles into a pool of
 * events rather than the events themselves: a sift moves primitives only, where moving
 * references paid the collector's write barrier at every level. (A four-ary heap paid when
 * every event sat in it; since the lanes below, it holds a few dozen entries and gained
 * nothing measurable: docs/performance.md.)
 *
 * <p>Repeating events wait in {@link Lane}s, one per period, not in the heap: an event that
 * reruns {@code period} after each run at {@code t} joins its lane at {@code t + period}, and
 * since runs come in order, every lane is already in (time, phase, insertion) order. The heap
 * holds the head of each lane beside the one-shot events, so a run's thousands of telemetry,
 * beaconing and detector tasks cost a ring-buffer append and a sift through a heap of a few
 * dozen entries, where they had sifted through all of them. The order, insertion numbers
 * included, is the one a single heap gives.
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
        final long phaseKey;
        final Task task;
        /** The lane of the event's period, which it reruns through; null for a one-shot. */
        final Lane lane;
        boolean cancelled;

        Event(Phase phase, Task task, Lane lane) {
            this.phaseKey = (long) phase.ordinal() << SEQ_BITS;
            this.task = task;
            this.lane = lane;
        }

        @Override
        public void cancel() {
            cancelled = true;
        }
    }

    /**
     * The repeating events of one period waiting for their next run, as a ring buffer in run
     * order; while it holds any, the heap holds its head under handle {@code -1 - index}.
     */
    private static final class Lane {
        final int index;
        final long period;
        long[] times = new long[16];
        long[] keys = new long[16];
        int[] handles = new int[16];
        int head;
        int count;

        Lane(int index, long period) {
            this.index = index;
            this.period = period;
        }

        void append(long time, long key, int h) {
            if (count == times.length) {
                times = unwrap(times, new long[2 * count]);
                keys = unwrap(keys, new long[2 * count]);
                handles = unwrap(handles, new int[2 * count]);
                head = 0;
            }
            int at = (head + count++) & (times.length - 1);
            times[at] = time;
            keys[at] = key;
            handles[at] = h;
        }

        /** Copies the full ring {@code from} into {@code to}, an array of its type, head first. */
        private <A> A unwrap(A from, A to) {
            System.arraycopy(from, head, to, 0, count - head);
            System.arraycopy(from, 0, to, count - head, head);
            return to;
        }

        void removeHead() {
            head = (head + 1) & (times.length - 1);
            count--;
        }
    }

    /** Insertion numbers take the low bits of an order key, the phase the bits above. */
    private static final int SEQ_BITS = 56;
    private static final int INITIAL_CAPACITY = 1024;

    private long[] times = new long[INITIAL_CAPACITY];
    private long[] keys = new long[INITIAL_CAPACITY];
    private int[] handles = new int[INITIAL_CAPACITY];
    private int size;
    /** Pending events by handle; free handles are stacked in {@link #free}. */
    private Event[] pool = new Event[INITIAL_CAPACITY];
    private int pooled;
    private int[] free = new int[INITIAL_CAPACITY];
    private int freeCount;
    private Lane[] lanes = new Lane[0];
    /** Events waiting in lanes behind their heads (the heads are counted in the heap). */
    private int queued;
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
        return size + queued;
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
        Event e = new Event(phase, task, period > 0 ? lane(period) : null);
        push(time, e.phaseKey | nextSeq++, acquire(e));
        return e;
    }

    /** Returns the lane of the events repeating every {@code period} ns, added if new. */
    private Lane lane(long period) {
        for (Lane lane : lanes) {
            if (lane.period == period) {
                return lane;
            }
        }
        int i = lanes.length;
        lanes = Arrays.copyOf(lanes, i + 1);
        lanes[i] = new Lane(i, period);
        return lanes[i];
    }

    /**
     * Runs every event due up to and including {@code endTime}, then sets the clock to
     * {@code endTime} (unless {@link #stop()} was called, which leaves it at the last event).
     */
    public void runUntil(long endTime) {
        stopped = false;
        while (!stopped) {
            if (size == 0 || times[0] > endTime) {
                now = Math.max(now, endTime);
                return;
            }
            long time = times[0];
            int h = handles[0];
            if (h < 0) {
                // A lane's head: run it, and let the lane's next event take its place.
                Lane lane = lanes[-1 - h];
                h = lane.handles[lane.head];
                lane.removeHead();
                if (lane.count > 0) {
                    queued--;
                    replaceTop(lane.times[lane.head], lane.keys[lane.head], -1 - lane.index);
                } else {
                    removeTop();
                }
            } else {
                removeTop();
            }
            Event e = pool[h];
            if (e.cancelled) {
                release(h);
                continue;
            }
            now = time;
            executed++;
            e.task.run(now);
            if (e.lane != null && !e.cancelled) {
                rerun(e.lane, time + e.lane.period, e.phaseKey | nextSeq++, h);
            } else {
                release(h);
            }
        }
    }

    /**
     * Queues repeating event {@code h} in its lane: it ran last of all the lane's events, so
     * it goes to the back, behind the lane's head in the heap if there is one.
     */
    private void rerun(Lane lane, long time, long key, int h) {
        lane.append(time, key, h);
        if (lane.count == 1) {
            push(time, key, -1 - lane.index);
        } else {
            queued++;
        }
    }

    /** Makes {@link #runUntil} return after the event now running. */
    public void stop() {
        stopped = true;
    }

    /** Returns a handle for {@code e}, now pending. */
    private int acquire(Event e) {
        int h;
        if (freeCount > 0) {
            h = free[--freeCount];
        } else {
            if (pooled == pool.length) {
                pool = Arrays.copyOf(pool, 2 * pooled);
                free = Arrays.copyOf(free, 2 * pooled);
            }
            h = pooled++;
        }
        pool[h] = e;
        return h;
    }

    private void release(int h) {
        pool[h] = null;
        free[freeCount++] = h;
    }

    /** Adds heap entry {@code h} (an event, or a lane's head if negative) at (time, key). */
    private void push(long time, long key, int h) {
        if (size == times.length) {
            int grown = 2 * size;
            times = Arrays.copyOf(times, grown);
            keys = Arrays.copyOf(keys, grown);
            handles = Arrays.copyOf(handles, grown);
        }
        int i = size++;
        // Sift up: move parents that come later down until the new event's place is found.
        while (i > 0) {
            int parent = (i - 1) >>> 1;
            if (!before(time, key, times[parent], keys[parent])) {
                break;
            }
            move(parent, i);
            i = parent;
        }
        set(i, time, key, h);
    }

    private void removeTop() {
        int last = --size;
        if (last > 0) {
            siftDown(times[last], keys[last], handles[last], last);
        }
    }

    /** Replaces the earliest entry by {@code h} at (time, key), which is not before it. */
    private void replaceTop(long time, long key, int h) {
        siftDown(time, key, h, size);
    }

    /** Places entry {@code h} from the root down, among the first {@code last} slots. */
    private void siftDown(long time, long key, int h, int last) {
        // Each time to the earliest of the children.
        int i = 0;
        while (true) {
            int first = 2 * i + 1;
            if (first >= last) {
                break;
            }
            int child = first;
            int end = Math.min(first + 2, last);
            for (int c = first + 1; c < end; c++) {
                if (before(times[c], keys[c], times[child], keys[child])) {
                    child = c;
                }
            }
            if (!before(times[child], keys[child], time, key)) {
                break;
            }
            move(child, i);
            i = child;
        }
        set(i, time, key, h);
    }

    private static boolean before(long timeA, long keyA, long timeB, long keyB) {
        return timeA < timeB || timeA == timeB && keyA < keyB;
    }

    private void move(int from, int to) {
        times[to] = times[from];
        keys[to] = keys[from];
        handles[to] = handles[from];
    }

    private void set(int i, long time, long key, int h) {
        times[i] = time;
        keys[i] = key;
        handles[i] = h;
    }
}
