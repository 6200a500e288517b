package org.mbcap.sim.copter;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assumptions.assumeThat;

import java.lang.management.ManagementFactory;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * {@code advance} is cheap and allocates nothing in steady state, so a fleet of 1000 runs in
 * fast time on the 2-core machine, whichever autopilot it flies.
 */
class PerformanceTest {

    private static VirtualCopter flyer(VehicleProfile p, long id) {
        double angle = id * 0.37;
        CopterMission m = CopterMission.simple(Flight.HOME, 20, List.of(
                Flight.at(2000 * Math.cos(angle), 2000 * Math.sin(angle)),
                Flight.at(2000 * Math.cos(angle) + 500, 2000 * Math.sin(angle) + 900)), true);
        return new VirtualCopter(id, p, p.defaults().withWpSpeed(10), m, new Wind(45, 2),
                GpsErrorModel.of(1, 0.3), new SplittableRandom(id), 0);
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource({"arducopter-3.5", "arducopter-4"})
    void thousandCoptersFlySixtySecondsAtTwentyHertzInWellUnderFiveSeconds(String name) {
        VehicleProfile p = VehicleProfile.byName(name).orElseThrow();
        List<VirtualCopter> fleet = new ArrayList<>();
        for (int i = 0; i < 1000; i++) {
            VirtualCopter c = flyer(p, i);
            c.arm();
            c.startMission();
            fleet.add(c);
        }
        long step = 50_000_000L;
        // CPU time of this thread, not wall time: a host busy with other work must not fail it.
        java.lang.management.ThreadMXBean cpu = java.lang.management.ManagementFactory
                .getThreadMXBean();
        long start = cpu.getCurrentThreadCpuTime();
        for (int k = 1; k <= 20 * 60; k++) {
            long now = k * step;
            for (VirtualCopter c : fleet) {
                c.advance(now, 0.05);
            }
        }
        double seconds = (cpu.getCurrentThreadCpuTime() - start) * 1e-9;
        assertThat(seconds).isLessThan(2.5);
        assertThat(fleet.get(0).lastReachedSeq()).isEqualTo(1);
        assertThat(fleet.get(0).trueGroundSpeed()).isGreaterThan(8);
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource({"arducopter-3.5", "arducopter-4"})
    void advanceAllocatesNothingInSteadyFlight(String name) {
        VehicleProfile p = VehicleProfile.byName(name).orElseThrow();
        java.lang.management.ThreadMXBean bean = ManagementFactory.getThreadMXBean();
        assumeThat(bean).isInstanceOf(com.sun.management.ThreadMXBean.class);
        com.sun.management.ThreadMXBean threads = (com.sun.management.ThreadMXBean) bean;
        assumeThat(threads.isThreadAllocatedMemorySupported()).isTrue();
        threads.setThreadAllocatedMemoryEnabled(true);
        VirtualCopter c = flyer(p, 3);
        c.arm();
        c.startMission();
        long step = 20_000_000L;
        long now = 0;
        // Through take-off and into the cruise of the 2 km first leg.
        for (int k = 0; k < 3_000; k++) {
            now += step;
            c.advance(now, 0.02);
        }
        long tid = Thread.currentThread().getId();
        long before = threads.getThreadAllocatedBytes(tid);
        for (int k = 0; k < 5_000; k++) {
            now += step;
            c.advance(now, 0.02);
        }
        long allocated = threads.getThreadAllocatedBytes(tid) - before;
        assertThat(c.lastReachedSeq()).isEqualTo(1);
        assertThat(c.trueGroundSpeed()).isGreaterThan(8);
        assertThat(allocated).as("bytes for 5000 steps").isLessThan(1024);
    }
}
