package org.mbcap.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.sim.cli.CliRun.run;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;

/** {@code mbcap-sim bench} in-process, on fleets small enough for the suite. */
class BenchCommandTest {

    @Test
    void printsOneRowPerSizeWithRatesAndHeap() {
        // Long enough to take some tenths of a second: /proc/stat counts in 10 ms ticks, and
        // a run shorter than one shows no steal figure at all ("-").
        CliRun o = run("bench", "--uavs", "10,20", "--seconds", "3000", "--warmup", "1",
                "--no-fork");
        assertThat(o.code()).as(o.err()).isEqualTo(ExitCodes.OK);
        assertThat(o.out()).contains(
                "mbcap-e, seed 1, 3000 s simulated per size after at least 1 s (wall) of "
                        + "warm-up on other seeds",
                "in this JVM (--no-fork), " + BenchFork.collector() + " collector");
        List<String> rows = rows(o);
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
            assertThat(Double.parseDouble(f[6])).as("peak heap").isPositive();
            assertThat(Double.parseDouble(f[8])).as("live heap").isPositive();
            assertThat(f[10]).isEqualTo(BenchFork.collector());
            assertThat(f[11]).as("steal").matches("\\d+%");
        }
    }

    @Test
    void eachSizeRunsInAFreshJvmOnTheThroughputCollector() {
        // The suite's JVM names no collector, so the child gets the throughput one.
        assertThat(BenchFork.ofThisJvm().jvmArguments()).contains(BenchFork.THROUGHPUT_COLLECTOR);
        CliRun o = run("bench", "--uavs", "12", "--seconds", "20", "--warmup", "0");
        assertThat(o.code()).as(o.err()).isEqualTo(ExitCodes.OK);
        assertThat(o.out()).contains("each size in a fresh JVM: ")
                .contains(BenchFork.THROUGHPUT_COLLECTOR);
        List<String> rows = rows(o);
        assertThat(rows).as(o.out()).hasSize(1);
        String[] f = rows.get(0).trim().split("\\s+");
        assertThat(f[0]).isEqualTo("12");
        assertThat(Long.parseLong(f[5])).as("deliveries").isPositive();
        // Reported by the child from its own collector beans: it did run on Parallel GC.
        assertThat(f[10]).isEqualTo("Parallel");
        assertThat(f[11]).as("steal").matches("\\d+%");
    }

    @Test
    void aCollectorTheUserChoseIsKeptAndADebuggerIsNotForked() {
        BenchFork f = BenchFork.of(List.of("-Xmx2g", "-XX:+UseSerialGC",
                "-agentlib:jdwp=transport=dt_socket,server=y,address=5005"), false);
        assertThat(f.jvmArguments()).containsExactly("-Xmx2g", "-XX:+UseSerialGC");
        assertThat(BenchFork.of(List.of("-Xmx2g"), false).jvmArguments())
                .containsExactly("-Xmx2g", BenchFork.THROUGHPUT_COLLECTOR);
        assertThat(BenchFork.of(List.of("-Xmx2g"), true).jvmArguments())
                .containsExactly("-Xmx2g", BenchFork.THROUGHPUT_COLLECTOR, BenchFork.HUGE_PAGES);
        assertThat(BenchFork.of(List.of("-XX:-UseTransparentHugePages"), true).jvmArguments())
                .containsExactly("-XX:-UseTransparentHugePages",
                        BenchFork.THROUGHPUT_COLLECTOR);
    }

    @Test
    void aChildThatFailsIsReportedNotHidden() throws Exception {
        BenchFork broken = BenchFork.of(List.of("-XX:+NoSuchOptionAnywhere"), false);
        List<String> lines = new ArrayList<>();
        int code = broken.run(List.of("--uavs", "3", "--no-fork", "--rows-only"), lines::add);
        assertThat(code).isNotZero();
        assertThat(lines).noneMatch(l -> l.matches("\\s+3\\s+.*"));
    }

    private static List<String> rows(CliRun o) {
        return o.out().lines().filter(l -> l.matches("\\s+\\d+\\s+.*MB\\s+\\S+\\s+\\S+"))
                .toList();
    }

    @Test
    void refusesANegativeWarmUp() {
        CliRun o = run("bench", "--uavs", "3", "--warmup", "-1");
        assertThat(o.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(o.err()).contains("--warmup must be >= 0, was -1.0");
    }

    @Test
    void aBadOptionIsNamedAlone() {
        CliRun o = run("bench", "--uavs", "0");
        assertThat(o.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(o.err().strip()).isEqualTo("mbcap-sim: --uavs: each fleet size must be >= 1,"
                + " was 0");
        assertThat(run("bench", "--seconds", "0").err()).contains("--seconds must be > 0")
                .doesNotContain("--uavs");
        assertThat(run("bench", "--protocol", "x").err()).contains("--protocol must be");
    }
}
