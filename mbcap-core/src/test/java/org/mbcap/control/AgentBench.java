package org.mbcap.control;

import java.io.IOException;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.time.Duration;
import java.time.InstantSource;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import java.util.function.Predicate;
import org.mbcap.geo.UtmPoint;
import org.mbcap.mission.FlightPlan;
import org.mbcap.mission.PlanWaypoint;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.protocol.ProtocolListener;
import org.mbcap.runtime.Clock;
import org.mbcap.runtime.ManualClock;
import org.mbcap.runtime.UavNode;
import org.mbcap.testkit.ScriptedCopter;

/**
 * One UAV's control agent served on a real UDP port of the loopback network, and a bare
 * companion socket next to it that sends hand-made commands and collects what the UAV sends.
 */
final class AgentBench implements AutoCloseable {

    /** How long a wait may take: polls return at once, a loaded host may need long. */
    static final int WAIT_SECONDS = 20;

    static final long UAV = 7;
    static final long COMPANION = 4242;

    final ManualClock clock = new ManualClock(1_000_000_000_000L);
    final LockedCopter copter;
    final UavNode node;
    final ControlAgent agent;
    final ControlEndpoint endpoint;
    final ControlSocket companion;
    final ControlCodec codec;
    final MessageCounter counter = new MessageCounter(InstantSource.system());
    final List<Envelope> received = new CopyOnWriteArrayList<>();
    /** What the companion socket let through and dropped, with the reasons. */
    final ControlInbox companionInbox;
    private final Thread reader;

    AgentBench(ControlSecurity uav, ControlSecurity companionSecurity, ExperimentHooks hooks,
            boolean started) throws IOException {
        FlightPlan plan = new FlightPlan(List.of(new PlanWaypoint(1, new UtmPoint(725_000,
                4_372_000, 30)), new PlanWaypoint(2, new UtmPoint(726_000, 4_372_000, 30))), 2);
        this.copter = new LockedCopter(new ScriptedCopter(plan, 10));
        this.node = new UavNode(UAV, MbcapParams.MBCAP_E, copter, (d, o, l) -> { }, plan, 10,
                ProtocolListener.IGNORE);
        InetAddress broadcast = InetAddress.getByName("127.255.255.255");
        int port = freePort();
        ControlSocket uavSocket = ControlSocket.open(broadcast, port);
        this.agent = new ControlAgent(new AgentSetup(UAV, copter, Optional.of(node), plan,
                hooks, started, "test-1"), uav, uavSocket, clock, InstantSource.system());
        this.companion = ControlSocket.open(broadcast, port);
        this.codec = new ControlCodec(companionSecurity);
        ControlInbox inbox = new ControlInbox("test companion", codec, Set.of(
                MessageType.STATUS, MessageType.ACK), InstantSource.system());
        this.companionInbox = inbox;
        copter.emit(clock.nanoTime());
        this.endpoint = ControlEndpoint.start(uavSocket, List.of(agent), Clock.system());
        this.reader = new Thread(() -> {
            byte[] buf = new byte[ControlProtocol.MAX_DATAGRAM_BYTES + 1];
            while (true) {
                try {
                    int n = companion.receive(buf, 0).orElseThrow().length();
                    inbox.accept(buf, 0, n).ifPresent(received::add);
                } catch (IOException e) {
                    return;
                }
            }
        }, "test-companion");
        reader.setDaemon(true);
        reader.start();
    }

    AgentBench(ControlSecurity both) throws IOException {
        this(both, both, CountingHooks.always(), true);
    }

    /** Encodes a fresh command (new counter, sent now) with the companion's codec. */
    byte[] command(long requestId, Action action, Target target) {
        return codec.encode(new Envelope(COMPANION, counter.next(),
                System.currentTimeMillis(), new Command(requestId, action, target)));
    }

    void send(byte[] bytes) throws IOException {
        companion.broadcast(bytes, 0, bytes.length);
    }

    /** Sends a fresh command for this UAV and returns its ack. */
    Ack order(long requestId, Action action) throws IOException {
        send(command(requestId, action, Target.uav(UAV)));
        return awaitAck(requestId);
    }

    Ack awaitAck(long requestId) {
        return (Ack) await(e -> e.message() instanceof Ack a && a.requestId() == requestId)
                .message();
    }

    StatusReport awaitStatus(Predicate<StatusReport> p) {
        return (StatusReport) await(e -> e.message() instanceof StatusReport s && p.test(s))
                .message();
    }

    Envelope await(Predicate<Envelope> p) {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(WAIT_SECONDS);
        while (System.nanoTime() < end) {
            for (Envelope e : received) {
                if (p.test(e)) {
                    return e;
                }
            }
            pause();
        }
        throw new AssertionError("nothing matching arrived in " + WAIT_SECONDS + " s; got "
                + received);
    }

    static void awaitTrue(BooleanSupplier condition, String what) {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(WAIT_SECONDS);
        while (System.nanoTime() < end) {
            if (condition.getAsBoolean()) {
                return;
            }
            pause();
        }
        throw new AssertionError("not within " + WAIT_SECONDS + " s: " + what);
    }

    /**
     * Waits until {@code expected} datagrams reached the companion's inbox, accepted or not, or
     * none arrived for 300 ms (the timer's statuses come a second apart), and returns how many
     * were accepted.
     */
    int awaitArrivalsSettle(int expected) {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(WAIT_SECONDS);
        long seen = -1;
        long quietSince = System.nanoTime();
        while (System.nanoTime() < end) {
            InboxStats s = companionInbox.stats();
            long arrived = s.accepted() + s.droppedTotal();
            if (arrived >= expected) {
                break;
            }
            if (arrived != seen) {
                seen = arrived;
                quietSince = System.nanoTime();
            } else if (System.nanoTime() - quietSince > TimeUnit.MILLISECONDS.toNanos(300)) {
                break;
            }
            pause();
        }
        return received.size();
    }

    private static void pause() {
        try {
            TimeUnit.MILLISECONDS.sleep(10);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new AssertionError("interrupted", e);
        }
    }

    static int freePort() throws IOException {
        try (DatagramSocket s = new DatagramSocket(0)) {
            return s.getLocalPort();
        }
    }

    static Duration seconds(long s) {
        return Duration.ofSeconds(s);
    }

    @Override
    public void close() {
        endpoint.close();
        companion.close();
    }
}
