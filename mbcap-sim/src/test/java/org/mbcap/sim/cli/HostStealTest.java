package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.Optional;
import java.util.OptionalDouble;
import org.junit.jupiter.api.Test;

/** The steal share between two CPU lines of /proc/stat. */
class HostStealTest {

    @Test
    void theShareIsStolenTimeOverAllTimeBetweenTheLines() {
        Optional<String> before = Optional.of("cpu  100 5 100 700 10 0 0 100 0 0");
        Optional<String> after = Optional.of("cpu  300 5 200 1300 10 0 0 300 7 0");
        // 200 user + 100 system + 600 idle + 200 steal; guest time is inside user already.
        assertThat(HostSteal.share(before, after)).hasValue(200.0 / 1100);
    }

    @Test
    void missingOrMalformedLinesGiveNoShare() {
        Optional<String> good = Optional.of("cpu  1 2 3 4 5 6 7 8 9 10");
        assertThat(HostSteal.share(Optional.empty(), good)).isEmpty();
        assertThat(HostSteal.share(good, Optional.of("cpu  1 2 3"))).isEmpty();
        assertThat(HostSteal.share(good, Optional.of("cpu  1 2 x 4 5 6 7 8"))).isEmpty();
        assertThat(HostSteal.share(good, good)).as("no time passed").isEmpty();
    }

    @Test
    void thisMachinesProcStatGivesAShareBetweenNoneAndAll() {
        // The suite runs on Linux (.ci/run needs ip and network namespaces).
        assertThat(Path.of("/proc/stat")).exists();
        Optional<String> before = HostSteal.sample();
        assertThat(before).isPresent();
        long until = System.nanoTime() + 50_000_000L;
        while (System.nanoTime() < until) {
            Thread.onSpinWait();
        }
        OptionalDouble share = HostSteal.share(before, HostSteal.sample());
        assertThat(share).isPresent();
        assertThat(share.getAsDouble()).isBetween(0.0, 1.0);
    }
}
