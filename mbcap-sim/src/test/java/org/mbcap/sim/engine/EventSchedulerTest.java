package org.mbcap.sim.engine;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.PriorityQueue;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class EventSchedulerTest {

    @Test
    void eventsRunByTimeThenPhaseThenInsertion() {
        EventScheduler s = new EventScheduler(0);
        List<String> log = new ArrayList<>();
        s.at(20, Phase.PHYSICS, t -> log.add("physics@20"));
        s.at(10, Phase.DETECTOR, t -> log.add("detector@10 first"));
        s.at(10, Phase.DETECTOR, t -> log.add("detector@10 second"));
        s.at(10, Phase.PHYSICS, t -> log.add("physics@10"));
        s.at(10, Phase.RADIO, t -> log.add("radio@10"));
        s.runUntil(100);
        assertThat(log).containsExactly("physics@10", "radio@10", "detector@10 first",
                "detector@10 second", "physics@20");
        assertThat(s.now()).isEqualTo(100);
    }

    @Test
    void theClockReadsTheEventTimeWhileItRuns() {
        EventScheduler s = new EventScheduler(5);
        List<Long> seen = new ArrayList<>();
        s.at(7, Phase.MONITOR, t -> seen.add(s.nanoTime()));
        s.at(9, Phase.MONITOR, seen::add);
        s.runUntil(8);
        assertThat(seen).containsExactly(7L);
        assertThat(s.now()).isEqualTo(8);
        s.runUntil(9);
        assertThat(seen).containsExactly(7L, 9L);
    }

    @Test
    void repeatingEventsRunAtAFixedRateUntilCancelled() {
        EventScheduler s = new EventScheduler(0);
        List<Long> runs = new ArrayList<>();
        Cancellable c = s.every(3, 10, Phase.BEACONING, runs::add);
        s.runUntil(35);
        assertThat(runs).containsExactly(3L, 13L, 23L, 33L);
        c.cancel();
        s.runUntil(100);
        assertThat(runs).hasSize(4);
    }

    @Test
    void aTaskCanScheduleAndCancelOthers() {
        EventScheduler s = new EventScheduler(0);
        List<String> log = new ArrayList<>();
        Cancellable later = s.at(50, Phase.MONITOR, t -> log.add("never"));
        s.at(10, Phase.MONITOR, t -> {
            later.cancel();
            s.after(5, Phase.MONITOR, u -> log.add("at " + u));
        });
        s.runUntil(100);
        assertThat(log).containsExactly("at 15");
        assertThat(s.executed()).isEqualTo(2);
    }

    @Test
    void stopEndsTheRunAfterTheCurrentEvent() {
        EventScheduler s = new EventScheduler(0);
        List<Long> runs = new ArrayList<>();
        s.every(0, 10, Phase.PHYSICS, t -> {
            runs.add(t);
            if (t == 20) {
                s.stop();
            }
        });
        s.runUntil(1000);
        assertThat(runs).containsExactly(0L, 10L, 20L);
        assertThat(s.now()).isEqualTo(20);
    }

    @Test
    void manyTiedEventsRunInTheSameOrderAsASortByTimePhaseInsertion() {
        // Scheduled from inside tasks too, with repeats and cancellations, as a run does.
        EventScheduler s = new EventScheduler(0);
        SplittableRandom random = new SplittableRandom(7);
        Phase[] phases = Phase.values();
        List<long[]> expected = new ArrayList<>();
        List<Long> ran = new ArrayList<>();
        for (int k = 0; k < 5000; k++) {
            long time = random.nextLong(200);
            Phase phase = phases[random.nextInt(phases.length)];
            long id = k;
            Cancellable c = s.at(time, phase, t -> ran.add(id));
            if (random.nextInt(10) == 0) {
                c.cancel();
            } else {
                expected.add(new long[] {time, phase.ordinal(), k});
            }
        }
        expected.sort(Comparator.<long[]>comparingLong(e -> e[0]).thenComparingLong(e -> e[1])
                .thenComparingLong(e -> e[2]));
        s.runUntil(1000);
        assertThat(ran).containsExactlyElementsOf(expected.stream().map(e -> e[2]).toList());
        assertThat(s.pending()).isZero();
    }

    @Test
    void eventsScheduledWhileRunningReuseFreedSlotsAndKeepTheOrder() {
        // Tasks schedule and cancel one-shot events as they run, so freed handles come back
        // into use; each event must run once, in (time, phase, insertion) order.
        EventScheduler s = new EventScheduler(0);
        SplittableRandom random = new SplittableRandom(11);
        Phase[] phases = Phase.values();
        List<long[]> ran = new ArrayList<>();
        List<Cancellable> open = new ArrayList<>();
        long[] inserted = {0};
        int[] live = {0};
        EventScheduler.Task[] task = new EventScheduler.Task[1];
        task[0] = now -> {
            for (int k = random.nextInt(4); k > 0 && inserted[0] < 20_000; k--) {
                Phase phase = phases[random.nextInt(phases.length)];
                long time = now + 1 + random.nextLong(50);
                long seq = inserted[0]++;
                long[] record = {time, phase.ordinal(), seq};
                open.add(s.at(time, phase, t -> {
                    ran.add(record);
                    task[0].run(t);
                }));
                live[0]++;
            }
            if (!open.isEmpty() && random.nextInt(8) == 0) {
                open.remove(random.nextInt(open.size())).cancel();
            }
        };
        for (int k = 0; k < 50; k++) {
            task[0].run(0);
        }
        s.runUntil(Long.MAX_VALUE / 2);
        assertThat(ran.size()).isGreaterThan(10_000);
        for (int k = 1; k < ran.size(); k++) {
            long[] a = ran.get(k - 1);
            long[] b = ran.get(k);
            boolean ordered = a[0] < b[0] || a[0] == b[0] && (a[1] < b[1]
                    || a[1] == b[1] && a[2] < b[2]);
            assertThat(ordered).as("event %d after %d", b[2], a[2]).isTrue();
        }
        assertThat(ran.stream().map(r -> r[2]).distinct().count()).isEqualTo(ran.size());
        assertThat(s.pending()).isZero();
    }

    /**
     * Repeating events of a few periods, one-shots scheduled from tasks, ties and cancellations:
     * the scheduler (repeats in lanes) must run them in exactly the order of one sorted queue
     * in which every run and rerun takes the next insertion number, the model below.
     */
    @Test
    void repeatingEventsInLanesRunInTheOrderOfOneSortedQueue() {
        EventScheduler real = new EventScheduler(0);
        SortedQueueModel model = new SortedQueueModel();
        List<String> realRuns = new ArrayList<>();
        List<String> modelRuns = new ArrayList<>();
        seed(real::at, real::every, realRuns, real::now);
        seed(model::at, model::every, modelRuns, () -> model.now);
        real.runUntil(600);
        model.runUntil(600);
        assertThat(realRuns.size()).isGreaterThan(20_000);
        assertThat(realRuns).isEqualTo(modelRuns);
        assertThat(real.pending()).isEqualTo(model.queue.size());
    }

    interface At {
        Cancellable at(long time, Phase phase, EventScheduler.Task task);
    }

    interface Every {
        Cancellable every(long first, long period, Phase phase, EventScheduler.Task task);
    }

    /**
     * Schedules the same workload on either scheduler: every choice comes from a hash of the
     * event and its run, never from a stream the two would consume in different orders.
     */
    private static void seed(At at, Every every, List<String> runs,
            java.util.function.LongSupplier now) {
        Phase[] phases = Phase.values();
        long[] periods = {3, 5, 5, 10, 7};
        List<Cancellable> repeating = new ArrayList<>();
        for (int k = 0; k < 300; k++) {
            long id = k;
            long h = RandomStreams.mix(id);
            long period = periods[(int) Math.floorMod(h, (long) periods.length)];
            Phase phase = phases[(int) Math.floorMod(h >>> 8, (long) phases.length)];
            long first = Math.floorMod(h >>> 16, 12L);
            int[] runCount = {0};
            repeating.add(every.every(first, period, phase, t -> {
                int n = runCount[0]++;
                runs.add("r" + id + "@" + t);
                long g = RandomStreams.mix(id * 1_000_003L + n);
                if (Math.floorMod(g, 4L) == 0) {
                    // A one-shot, often tied with the repeats of its time and phase.
                    long delay = Math.floorMod(g >>> 4, 6L);
                    Phase p = phases[(int) Math.floorMod(g >>> 12, (long) phases.length)];
                    at.at(now.getAsLong() + delay, p, u -> runs.add("o" + id + "/" + n + "@" + u));
                }
                if (Math.floorMod(g >>> 20, 997L) == 0) {
                    repeating.get((int) Math.floorMod(g >>> 30, (long) repeating.size())).cancel();
                }
            }));
        }
    }

    /** The order the scheduler promises, kept the plain way: one priority queue of all. */
    private static final class SortedQueueModel {
        record Item(long time, int phase, long seq, long period, EventScheduler.Task task,
                boolean[] cancelled) {
        }

        final PriorityQueue<Item> queue = new PriorityQueue<>(Comparator
                .comparingLong(Item::time).thenComparingInt(Item::phase)
                .thenComparingLong(Item::seq));
        long seq;
        long now;

        Cancellable at(long time, Phase phase, EventScheduler.Task task) {
            return every(time, 0, phase, task);
        }

        Cancellable every(long first, long period, Phase phase, EventScheduler.Task task) {
            boolean[] cancelled = {false};
            queue.add(new Item(first, phase.ordinal(), seq++, period, task, cancelled));
            return () -> cancelled[0] = true;
        }

        void runUntil(long end) {
            while (!queue.isEmpty() && queue.peek().time() <= end) {
                Item e = queue.poll();
                if (e.cancelled()[0]) {
                    continue;
                }
                now = e.time();
                e.task().run(now);
                if (e.period() > 0 && !e.cancelled()[0]) {
                    queue.add(new Item(e.time() + e.period(), e.phase(), seq++, e.period(),
                            e.task(), e.cancelled()));
                }
            }
            now = Math.max(now, end);
        }
    }

    @Test
    void refusesThePast() {
        EventScheduler s = new EventScheduler(100);
        assertThatThrownBy(() -> s.at(99, Phase.PHYSICS, t -> { }))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
