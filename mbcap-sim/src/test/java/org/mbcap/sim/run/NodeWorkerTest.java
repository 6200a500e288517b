package org.mbcap.sim.run;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The second thread of a fast-time run: order, hand-over and failures. */
class NodeWorkerTest {

    @Test
    void runsJobsInTheOrderPostedOnItsOwnThread() {
        List<Long> ran = Collections.synchronizedList(new ArrayList<>());
        List<Boolean> onWorker = Collections.synchronizedList(new ArrayList<>());
        try (NodeWorker w = new NodeWorker("test-worker")) {
            NodeWorker[] self = {w};
            // More jobs than the ring holds, so posting must wait for the worker to catch up.
            for (long t = 0; t < 20_000; t++) {
                w.post(now -> {
                    ran.add(now);
                    onWorker.add(self[0].isCurrentThread());
                }, t);
            }
            w.awaitAll();
            assertThat(w.isCurrentThread()).isFalse();
        }
        assertThat(ran).hasSize(20_000);
        for (int i = 0; i < ran.size(); i++) {
            assertThat(ran.get(i)).isEqualTo(i);
        }
        assertThat(onWorker).containsOnly(true);
    }

    @Test
    void awaitDoneReturnsOnlyOnceThatJobAndEveryOneBeforeItRan() throws Exception {
        long[] state = new long[2];
        try (NodeWorker w = new NodeWorker("test-worker")) {
            w.post(now -> sleep(50), 0);
            long second = w.post(now -> state[0] = 7, 1);
            w.post(now -> {
                sleep(50);
                state[1] = 9;
            }, 2);
            w.awaitDone(second);
            // The plain writes of the jobs up to the one awaited are visible here.
            assertThat(state[0]).isEqualTo(7);
            assertThat(w.posted()).isEqualTo(3);
            w.awaitAll();
            assertThat(state[1]).isEqualTo(9);
        }
    }

    @Test
    void aFanoutGetsItsOwnCopyOfTheReceivers() {
        List<String> got = Collections.synchronizedList(new ArrayList<>());
        int[] receivers = {3, 1, 4};
        try (NodeWorker w = new NodeWorker("test-worker")) {
            w.post(now -> sleep(30), 0);
            byte[] frame = {1, 2, 3};
            w.post((from, data, length, now, rs, n) -> {
                for (int k = 0; k < n; k++) {
                    got.add(from + ":" + data[0] + "/" + length + "@" + now + ">" + rs[k]);
                }
            }, 7, frame, 3, 55, receivers, 2);
            // The caller reuses its array at once, as the channel does for its next frame.
            receivers[0] = 99;
            w.awaitAll();
        }
        assertThat(got).containsExactly("7:1/3@55>3", "7:1/3@55>1");
    }

    @Test
    void aJobThatThrowsIsRethrownToTheOwner() {
        NodeWorker w = new NodeWorker("test-worker");
        w.post(now -> {
            throw new IllegalStateException("boom at " + now);
        }, 42);
        assertThatThrownBy(w::awaitAll).isInstanceOf(IllegalStateException.class)
                .hasMessage("boom at 42");
        w.close();
    }

    private static void sleep(long millis) {
        try {
            Thread.sleep(millis);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
