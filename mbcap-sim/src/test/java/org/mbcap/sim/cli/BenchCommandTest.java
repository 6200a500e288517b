package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.sim.cli.CliRun.run;

import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;

/** {@code mbcap-sim bench} in-process, on fleets small enough for the suite. */
class BenchCommandTest {

    @Test
    void printsOneRowPerSizeWithRatesAndHeap() {
        CliRun o = run("bench", "--uavs", "10,20", "--seconds", "60", "--warmup", "1");
        assertThat(o.code()).as(o.err()).isEqualTo(ExitCodes.OK);
        assertThat(o.out()).contains(
                "mbcap-e, seed 1, 60 s simulated per size after 1 s (wall) of warm-up");
        List<String> rows = o.out().lines().filter(l -> l.matches("\\s+\\d+\\s+.*MB")).toList();
        assertThat(rows).hasSize(2);
        for (int i = 0; i < 2; i++) {
            String[] f = rows.get(i).trim().split("\\s+");
            assertThat(Integer.parseInt(f[0])).isEqualTo(i == 0 ? 10 : 20);
            double wallRate = Double.parseDouble(f[1]);
            double cpuRate = Double.parseDouble(f[3]);
            assertThat(wallRate).as(Arrays.toString(f)).isGreaterThan(1);
            // One thread flies the run, timed over the same span: it cannot have used much
            // more CPU than wall time (the two clocks differ by microseconds here).
            assertThat(cpuRate).as(Arrays.toString(f)).isGreaterThan(wallRate * 0.8);
            assertThat(Long.parseLong(f[5])).as("deliveries").isPositive();
        }
    }

    @Test
    void refusesANegativeWarmUp() {
        CliRun o = run("bench", "--uavs", "3", "--warmup", "-1");
        assertThat(o.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(o.err()).contains("bad --protocol, --seconds, --warmup or --uavs");
    }
}
