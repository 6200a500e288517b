package org.mbcap.sim.sitl;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Collections;
import java.util.List;
import org.junit.jupiter.api.Test;

/** Stream rates on the vehicle clock (mavlink-notes §2.3), with no thread and no socket. */
class StreamSchedulerTest {

    private static final long MS = 1_000_000L;

    private static int count(List<StreamedMessage> due, StreamedMessage m) {
        return Collections.frequency(due, m);
    }

    @Test
    void nothingIsSentUntilAskedThenTheGroupAtItsRate() {
        StreamScheduler s = new StreamScheduler();
        assertThat(s.due(0)).isEmpty();
        assertThat(s.due(5000 * MS)).isEmpty();
        s.requestDataStream(6, 4, true, 5000 * MS);                  // POSITION at 4 Hz
        List<StreamedMessage> first = s.due(5000 * MS);
        assertThat(first).containsExactlyInAnyOrder(StreamedMessage.GLOBAL_POSITION_INT,
                StreamedMessage.LOCAL_POSITION_NED);
        int n = 0;
        for (long t = 5001; t <= 15_000; t++) {
            n += count(s.due(t * MS), StreamedMessage.GLOBAL_POSITION_INT);
        }
        assertThat(n).isEqualTo(40);                                 // 10 s at 4 Hz
        assertThat(s.intervalMicros(StreamedMessage.ATTITUDE)).isEqualTo(-1);
    }

    @Test
    void setMessageIntervalOverridesStopsAndRestoresTheGroupRate() {
        StreamScheduler s = new StreamScheduler();
        s.requestDataStream(0, 2, true, 0);                           // ALL at 2 Hz
        s.setInterval(StreamedMessage.ATTITUDE, 100_000, 0);          // 10 Hz
        assertThat(s.intervalMicros(StreamedMessage.ATTITUDE)).isEqualTo(100_000);
        assertThat(s.intervalMicros(StreamedMessage.VFR_HUD)).isEqualTo(500_000);
        s.setInterval(StreamedMessage.VFR_HUD, -1, 0);
        assertThat(s.intervalMicros(StreamedMessage.VFR_HUD)).isEqualTo(-1);
        s.setInterval(StreamedMessage.ATTITUDE, 0, 0);
        assertThat(s.intervalMicros(StreamedMessage.ATTITUDE)).isEqualTo(500_000);
        s.requestDataStream(0, 4, false, 0);                          // stop ALL
        s.due(0);
        assertThat(s.due(10_000 * MS)).isEmpty();
    }

    @Test
    void aHeldUpSchedulerCatchesUpTheLastSecondAndSkipsTheRest() {
        StreamScheduler s = new StreamScheduler();
        s.setInterval(StreamedMessage.GLOBAL_POSITION_INT, 100_000, 0);   // 10 Hz
        assertThat(s.due(0)).hasSize(1);
        assertThat(count(s.due(350 * MS), StreamedMessage.GLOBAL_POSITION_INT)).isEqualTo(3);
        // Held up 4.65 s: the 10 sends of the last second go out, the older 36 do not.
        assertThat(count(s.due(5000 * MS), StreamedMessage.GLOBAL_POSITION_INT)).isEqualTo(10);
        assertThat(count(s.due(5100 * MS), StreamedMessage.GLOBAL_POSITION_INT)).isEqualTo(1);
        assertThat(s.due(5150 * MS)).isEmpty();
    }
}
