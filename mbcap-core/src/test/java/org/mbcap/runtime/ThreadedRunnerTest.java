package org.mbcap.runtime;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.util.List;
import java.util.Set;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;
import org.mbcap.geo.UtmPoint;
import org.mbcap.mission.FlightPlan;
import org.mbcap.mission.PlanWaypoint;
import org.mbcap.net.UdpBroadcastRadio;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.protocol.ProtocolListener;
import org.mbcap.testkit.ScriptedCopter;

/** Three named threads per UAV, beacons over real UDP between two nodes. */
class ThreadedRunnerTest {

    private static FlightPlan plan(double x) {
        return new FlightPlan(List.of(new PlanWaypoint(1, new UtmPoint(x, 0, 30)),
                new PlanWaypoint(2, new UtmPoint(x + 1000, 0, 30))), 2);
    }

    @Test
    void twoNodesOnThreadsHearEachOtherOverUdp() throws Exception {
        int port;
        try (DatagramSocket s = new DatagramSocket(0)) {
            port = s.getLocalPort();
        }
        InetAddress bcast = InetAddress.getByName("127.255.255.255");
        Clock clock = Clock.system();
        try (UdpBroadcastRadio ra = UdpBroadcastRadio.open(bcast, port);
                UdpBroadcastRadio rb = UdpBroadcastRadio.open(bcast, port)) {
            ScriptedCopter ca = new ScriptedCopter(plan(0), 10);
            ScriptedCopter cb = new ScriptedCopter(plan(300), 10);
            UavNode a = new UavNode(41, MbcapParams.MBCAP_E, ca, ra, plan(0), 10,
                    ProtocolListener.IGNORE);
            UavNode b = new UavNode(42, MbcapParams.MBCAP_E, cb, rb, plan(300), 10,
                    ProtocolListener.IGNORE);
            ca.emitTelemetry(clock.nanoTime());  // a hovering copter: one sample suffices
            cb.emitTelemetry(clock.nanoTime());
            try (ThreadedRunner runA = new ThreadedRunner(a, clock, ra);
                    ThreadedRunner runB = new ThreadedRunner(b, clock, rb)) {
                runA.start();
                runB.start();
                assertThat(runA.threadNames()).containsExactly("uav-41-beaconing",
                        "uav-41-listener", "uav-41-detector");
                Set<String> live = Thread.getAllStackTraces().keySet().stream()
                        .map(Thread::getName).collect(Collectors.toSet());
                assertThat(live).contains("uav-42-beaconing", "uav-42-listener",
                        "uav-42-detector");
                long deadline = System.nanoTime() + 20_000_000_000L;
                while ((a.heardFrom(42).isEmpty() || b.heardFrom(41).isEmpty())
                        && System.nanoTime() < deadline) {
                    Thread.sleep(20);
                }
                assertThat(a.heardFrom(42)).hasValueSatisfying(h -> assertThat(
                        h.beacon().position()).isEqualTo(new UtmPoint(300, 0, 30)));
                assertThat(b.heardFrom(41)).isPresent();
                // 5 beacons a second each, and each also hears its own: allow for a loaded host.
                deadline = System.nanoTime() + 20_000_000_000L;
                while ((b.listener().stats().stored() < 4 || b.listener().stats().own() < 4)
                        && System.nanoTime() < deadline) {
                    Thread.sleep(20);
                }
                assertThat(b.listener().stats().stored()).isGreaterThanOrEqualTo(4);
                assertThat(b.listener().stats().own()).isGreaterThanOrEqualTo(4);
                assertThat(runA.taskFailures()).isZero();
            }
        }
    }

    @Test
    void aTaskThatThrowsIsCountedAndItsThreadGoesOn() throws Exception {
        ScriptedCopter c = new ScriptedCopter(plan(0), 10);
        AtomicInteger sends = new AtomicInteger();  // written by the beaconing thread
        UavNode n = new UavNode(5, MbcapParams.MBCAP_E, c, (d, o, l) -> {
            sends.incrementAndGet();
            throw new IllegalStateException("boom");
        }, plan(0), 10, ProtocolListener.IGNORE);
        c.emitTelemetry(System.nanoTime());
        try (ThreadedRunner run = new ThreadedRunner(n, Clock.system(), buffer -> {
            throw new IOException("no radio in this test");
        })) {
            run.start();
            // Polls rather than sleeping a fixed time: a loaded host may run the tasks late.
            long deadline = System.nanoTime() + 20_000_000_000L;
            while ((run.taskFailures() < 2 || sends.get() < 3) && System.nanoTime() < deadline) {
                Thread.sleep(20);
            }
            assertThat(run.taskFailures()).isGreaterThanOrEqualTo(2);
            assertThat(sends.get()).isGreaterThanOrEqualTo(3);
        }
    }
}
