package org.mbcap.sim.engine;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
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

    @Test
    void refusesThePast() {
        EventScheduler s = new EventScheduler(100);
        assertThatThrownBy(() -> s.at(99, Phase.PHYSICS, t -> { }))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
