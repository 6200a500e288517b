package org.mbcap.sim.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** When a two-thread run moves its work to one thread and back. */
class ThreadChoiceTest {

    private static final long MS = 1_000_000;

    /** Flies {@code seconds} seconds of {@code two} ms each on two threads, {@code one} on one. */
    private static List<Boolean> fly(ThreadChoice c, int seconds, long two, long one) {
        List<Boolean> modes = new ArrayList<>();
        for (int s = 0; s < seconds; s++) {
            boolean onTwo = c.twoThreads();
            modes.add(onTwo);
            c.second((onTwo ? two : one) * MS);
        }
        return modes;
    }

    @Test
    void whereTwoThreadsAreFasterItTriesOneRarelyAndComesBack() {
        ThreadChoice c = new ThreadChoice(true);
        List<Boolean> modes = fly(c, 600, 30, 40);
        assertThat(modes.subList(0, ThreadChoice.FIRST_STAY)).containsOnly(true);
        // A trial: the switch's second and the compared ones, then back.
        int trial = ThreadChoice.COMPARED + 1;
        assertThat(modes.subList(ThreadChoice.FIRST_STAY, ThreadChoice.FIRST_STAY + trial))
                .containsOnly(false);
        assertThat(modes.get(ThreadChoice.FIRST_STAY + trial)).isTrue();
        // Trials after stays of 30, 60, 120 and 240 s: four in ten minutes.
        long onOne = modes.stream().filter(m -> !m).count();
        assertThat(onOne).isEqualTo(4L * trial);
        assertThat(c.shareOnTwo()).isEqualTo(1 - onOne / 600.0);
    }

    @Test
    void whereOneThreadIsFasterItMovesThereAndStays() {
        ThreadChoice c = new ThreadChoice(true);
        List<Boolean> modes = fly(c, 300, 40, 30);
        int switched = ThreadChoice.FIRST_STAY;
        assertThat(modes.subList(switched, 300)).filteredOn(m -> !m)
                .hasSizeGreaterThan(300 - switched - 4 * (ThreadChoice.COMPARED + 1));
        // Its own trials of two threads come back each time.
        assertThat(modes.get(299)).isFalse();
        assertThat(c.shareOnTwo()).isLessThan(0.25);
    }

    @Test
    void aSmallDifferenceIsNotASwitch() {
        ThreadChoice c = new ThreadChoice(true);
        // One thread 5 % faster: within the margin, the host's noise could give that.
        List<Boolean> modes = fly(c, 300, 40, 38);
        assertThat(modes.get(299)).isTrue();
        assertThat(modes.stream().filter(m -> !m).count()).isLessThan(25L);
    }

    @Test
    void whenTheHostChangesTheChoiceFollows() {
        ThreadChoice c = new ThreadChoice(true);
        fly(c, 100, 40, 30);
        assertThat(c.twoThreads()).isFalse();
        // The busy neighbour is gone: two threads win the next trial of them.
        List<Boolean> after = fly(c, 200, 25, 35);
        assertThat(after.get(199)).isTrue();
    }

    @Test
    void aOneThreadRunNeverSwitches() {
        ThreadChoice c = new ThreadChoice(false);
        assertThat(fly(c, 1000, 10, 40)).containsOnly(false);
        assertThat(c.shareOnTwo()).isZero();
    }
}
