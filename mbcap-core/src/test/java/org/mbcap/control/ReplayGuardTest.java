package org.mbcap.control;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.time.Instant;
import java.time.InstantSource;
import java.util.Optional;
import org.junit.jupiter.api.Test;

/** Freshness (docs/protocol.md): the time window both ways, per-sender counters, forgetting. */
class ReplayGuardTest {

    private static final long NOW = Messages.NOW;

    private static Optional<DropReason> check(ReplayGuard g, long sender, long counter,
            long sentAt) {
        return g.check(sender, counter, sentAt, NOW).map(ControlDecode.Rejected::reason);
    }

    @Test
    void messagesOutsideTheWindowAreStaleEitherWay() {
        ReplayGuard g = new ReplayGuard(Duration.ofSeconds(30), 10);
        assertThat(check(g, 1, 1, NOW - 30_000)).isEmpty();
        assertThat(check(g, 1, 2, NOW - 30_001)).contains(DropReason.STALE);
        assertThat(check(g, 1, 3, NOW + 30_001)).contains(DropReason.STALE);
        assertThat(g.check(1, 4, NOW - 45_000, NOW).orElseThrow().detail())
                .contains("45.0 s ago");
        // A stale message does not consume its counter.
        assertThat(check(g, 1, 2, NOW)).isEmpty();
    }

    @Test
    void aCounterNotAboveTheLastOfItsSenderIsAReplay() {
        ReplayGuard g = new ReplayGuard(Duration.ofSeconds(30), 10);
        assertThat(check(g, 1, 10, NOW)).isEmpty();
        assertThat(check(g, 1, 10, NOW)).contains(DropReason.REPLAYED);
        assertThat(check(g, 1, 9, NOW)).contains(DropReason.REPLAYED);
        assertThat(check(g, 2, 9, NOW)).isEmpty();   // counters are per sender
        assertThat(check(g, 1, 11, NOW)).isEmpty();
    }

    @Test
    void sendersSilentForTwoWindowsAreForgottenWhenFull() {
        ReplayGuard g = new ReplayGuard(Duration.ofSeconds(1), 2);
        assertThat(g.check(1, 5, NOW - 3_000, NOW - 3_000)).isEmpty();
        assertThat(g.check(2, 5, NOW, NOW)).isEmpty();
        assertThat(g.check(3, 5, NOW, NOW)).isEmpty();
        assertThat(g.senders()).isEqualTo(2);
        // Sender 1's old message could only come back stale.
        assertThat(check(g, 1, 5, NOW - 3_000)).contains(DropReason.STALE);
        // Even fresh senders are bounded.
        assertThat(g.check(4, 5, NOW, NOW)).isEmpty();
        assertThat(g.senders()).isEqualTo(2);
    }

    @Test
    void aCounterStartsFromTheWallClockAndAlwaysGrows() {
        Instant[] t = {Instant.ofEpochMilli(NOW)};
        InstantSource wall = () -> t[0];
        MessageCounter c = new MessageCounter(wall);
        long a = c.next();
        long b = c.next();
        assertThat(a).isEqualTo(NOW * 1000);
        assertThat(b).isEqualTo(a + 1);
        t[0] = t[0].minusSeconds(60);   // the clock went back
        assertThat(c.next()).isGreaterThan(b);
        // A restarted sender goes on above its old counters.
        t[0] = Instant.ofEpochMilli(NOW + 1);
        assertThat(new MessageCounter(wall).next()).isGreaterThan(b);
    }

    /**
     * Issue 23, item 10: once it held 1024 senders the guard sorted them all on every message,
     * so a flood of fresh sender ids (anyone may send them with --insecure) cost a sort each.
     * Forgetting is now constant time: 200 000 fresh senders take well under a second.
     */
    @Test
    void aFloodOfFreshSendersStaysBoundedAtAConstantCostAMessage() {
        ReplayGuard g = new ReplayGuard(Duration.ofSeconds(30), ReplayGuard.DEFAULT_MAX_SENDERS);
        long t0 = System.nanoTime();
        for (long id = 1; id <= 200_000; id++) {
            assertThat(g.check(id, 1, NOW, NOW)).isEmpty();
        }
        double seconds = (System.nanoTime() - t0) / 1e9;
        assertThat(g.senders()).isEqualTo(ReplayGuard.DEFAULT_MAX_SENDERS);
        assertThat(seconds).as("200 000 fresh senders [s]").isLessThan(3);
        // The most recent ones are kept; a replay of theirs is still refused.
        assertThat(check(g, 200_000, 1, NOW)).contains(DropReason.REPLAYED);
        assertThat(g.check(1, 1, NOW, NOW)).as("the first was forgotten").isEmpty();
    }

    @Test
    void aRestoredGuardRefusesWhatWasAcceptedBeforeForTwoWindows() {
        ReplayGuard before = new ReplayGuard(Duration.ofSeconds(30), 10);
        assertThat(before.check(4242, 1_000, NOW, NOW)).isEmpty();
        ReplayGuard after = new ReplayGuard(Duration.ofSeconds(30), 10);
        after.restore(before.snapshot(), NOW + 10_000);
        assertThat(check(after, 4242, 1_000, NOW + 10_000)).contains(DropReason.REPLAYED);
        assertThat(after.check(4242, 1_001, NOW + 10_000, NOW + 10_000)).isEmpty();
        // Restoring an older counter never takes a sender back.
        after.restore(java.util.Map.of(4242L, 5L), NOW + 10_000);
        assertThat(check(after, 4242, 1_001, NOW + 10_000)).contains(DropReason.REPLAYED);
    }
}
