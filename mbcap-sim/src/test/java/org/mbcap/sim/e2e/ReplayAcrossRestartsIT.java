package org.mbcap.sim.e2e;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.SocketTimeoutException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;
import java.util.stream.IntStream;
import org.assertj.core.api.SoftAssertions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.control.Action;
import org.mbcap.control.ControlCodec;
import org.mbcap.control.ControlDecode;
import org.mbcap.control.ControlProtocol;
import org.mbcap.control.ControlSecurity;
import org.mbcap.control.ControlSocket;
import org.mbcap.control.FleetKey;
import org.mbcap.control.StatusReport;
import org.mbcap.control.Target;
import org.mbcap.mission.QgcWplWriter;
import org.mbcap.protocol.ProtocolActivity;
import org.mbcap.runtime.Clock;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioLoader;
import org.mbcap.sim.scenario.UavSpec;
import org.mbcap.sim.sitl.SitlOptions;
import org.mbcap.sim.sitl.SitlServer;

/**
 * Issue 23, attacks 4 and 6, with real jars in two network namespaces, on the ground:
 * <ol>
 * <li>UAV A restarts, B is gone, and an eavesdropper replays B's beacons recorded before.
 * Before, a freshly started A accepted them all (the counters lived in memory); now A refuses
 * them as replays, logged with why (what it accepted is kept in its state file).</li>
 * <li>The eavesdropper replays to the restarted A the land command the pilot sent it before
 * (on the ground a land stops the protocol for good). Before, A obeyed it; now it drops it as
 * a replay and its protocol stays active.</li>
 * </ol>
 * Attack 5 (a sender restarted with its clock an hour behind) is shown by ReplayStateTest and
 * BeaconAuthTest: under faketime the jar's MAVLink link was too slow to come up reliably here.
 * Each is checked softly, so a run against an older jar ({@code -Dmbcap.uav.jar=PATH}) shows
 * both. About a minute; needs root and iproute2.
 */
class ReplayAcrossRestartsIT {

    private static final Path SCENARIO = Path.of("src/test/resources/e2e", "face-to-face.json");
    private static final long READY_SECONDS = 90;

    private Path dir;
    private TestNetwork net;
    private SitlServer sitl;
    private Path keyFile;
    private int beaconPort;
    private int controlPort;
    private List<UavSpec> uavs;

    @Test
    @Timeout(value = 4, unit = TimeUnit.MINUTES)
    void aRestartedReceiverRefusesTheBeaconsAndTheLandItHeardBeforeItsRestart(
            @TempDir Path tmp) throws Exception {
        dir = tmp;
        Scenario scenario = ScenarioLoader.load(SCENARIO);
        uavs = scenario.uavs();
        FleetKey key = FleetKey.generate(new SecureRandom());
        keyFile = dir.resolve("fleet.key");
        key.write(keyFile, false);
        beaconPort = UavJars.freeUdpPort();
        controlPort = UavJars.freeUdpPort();
        long[] ids = IntStream.range(0, 2).mapToLong(TestNetwork::macNumber).toArray();
        long a = ids[0];
        long b = ids[1];
        ControlCodec codec = new ControlCodec(ControlSecurity.signed(key));
        SoftAssertions soft = new SoftAssertions();
        List<byte[]> recorded;
        List<String> sitlLog = new CopyOnWriteArrayList<>();
        try (TestNetwork network = TestNetwork.create(2);
                SitlServer server = SitlServer.start(new SitlOptions(2, UavJars.homes(uavs), 0,
                        1.0, InetAddress.getByName(network.bridgeAddress()), 0, sitlLog::add),
                        Clock.system());
                ControlSocket control = ControlSocket.open(
                        InetAddress.getByName(network.broadcastAddress()), controlPort);
                DatagramSocket air = listener(beaconPort)) {
            net = network;
            sitl = server;
            Process uavA = start(0, "a1");
            Process uavB = start(1, "b1");
            awaitReady(uavA, "a1");
            awaitReady(uavB, "b1");
            assertThat(status(control, codec, a, s -> s.peersHeard() == 1, 15)).as("A hears B")
                    .isPresent();
            recorded = record(air, b, 3);
            assertThat(recorded).as("B's beacons recorded off the air").hasSizeGreaterThan(5);
            // The pilot lands A on the ground: its protocol stops for good.
            Companion companion = new Companion(control, key);
            companion.command(Action.LAND, Target.uav(a), a);
            byte[] land = companion.lastCommandSent();
            assertThat(status(control, codec, a, s -> activity(s) == ProtocolActivity.STOPPED,
                    5)).isPresent();

            // Attack 4: A restarts, B is gone, B's recorded beacons come back.
            stop(uavB);
            stop(uavA);
            uavA = start(0, "a2");
            awaitReady(uavA, "a2");
            DatagramSocket replayer = new DatagramSocket(0);
            InetSocketAddress to = new InetSocketAddress(network.broadcastAddress(), beaconPort);
            replayer.setBroadcast(true);
            for (int round = 0; round < 5; round++) {
                for (byte[] d : recorded) {
                    replayer.send(new DatagramPacket(d, d.length, to));
                    TimeUnit.MILLISECONDS.sleep(60);
                }
            }
            soft.assertThat(status(control, codec, a, s -> s.peersHeard() > 0, 3))
                    .as("attack 4: the restarted A took B's recorded beacons for B").isEmpty();

            // Attack 6: the land A obeyed before its restart comes back.
            control.broadcast(land, 0, land.length);
            TimeUnit.SECONDS.sleep(2);
            Optional<StatusReport> after = status(control, codec, a, s -> true, 5);
            soft.assertThat(after.map(ReplayAcrossRestartsIT::activity))
                    .as("attack 6: the protocol of the restarted A after the replayed land")
                    .contains(ProtocolActivity.ACTIVE);
            soft.assertThat(after.map(StatusReport::dropped).orElse(0L))
                    .as("the replayed land was dropped").isPositive();
            replayer.close();
            stop(uavA);
        }
        List<JsonNode> a2 = UavJars.events(dir.resolve("a2/events.jsonl"));
        List<JsonNode> refused = UavJars.named(a2, "beacon_rejected");
        soft.assertThat(refused).as("A's refusals of the replayed beacons, logged with why")
                .anyMatch(e -> List.of("REPLAYED", "OLD_EPOCH").contains(e.get("reason").asText())
                        && e.get("detail").asText().contains("sender " + b));
        soft.assertThat(UavJars.named(a2, "beacons_from")).as("A heard nobody after its restart")
                .isEmpty();
        System.out.printf(Locale.ROOT, "replays across restarts: %d of B's beacons replayed "
                + "5 times; A refused after its restart: %s%n", recorded.size(), refused.stream()
                .map(e -> e.get("reason").asText() + "=" + e.get("total").asLong()).toList());
        soft.assertAll();
    }

    private static ProtocolActivity activity(StatusReport s) {
        return s.protocol().map(p -> p.activity()).orElse(null);
    }

    /** Starts UAV {@code i} logging in {@code name} (its state beside, in this test's folder). */
    private Process start(int i, String name) throws Exception {
        Path uav = Files.createDirectories(dir.resolve("uav" + (i + 1)));
        Path mission = uav.resolve("mission.waypoints");
        QgcWplWriter.write(uavs.get(i).mission(), mission);
        List<String> cmd = new ArrayList<>();
        cmd.addAll(List.of(UavJars.java(), "-Xmx64m", "-jar", UavJars.jar().toString(),
                "--fc", "tcp:" + net.bridgeAddress() + ":" + sitl.port(i),
                "--mission", mission.toString(),
                "--broadcast", net.broadcastAddress() + ":" + beaconPort,
                "--id", "auto", "--log", dir.resolve(name).toString(),
                "--fleet-key", keyFile.toString(),
                "--control-port", Integer.toString(controlPort)));
        return net.start(i, cmd, dir.resolve(name + ".out"));
    }

    private void awaitReady(Process p, String name) throws InterruptedException {
        long t0 = System.nanoTime();
        UavJars.awaitOutput(p, dir.resolve(name + ".out"), "ready: waiting for the start "
                + "command", READY_SECONDS, name);
        System.out.printf(Locale.ROOT, "replays across restarts: %s ready after %.1f s more%n",
                name, (System.nanoTime() - t0) / 1e9);
    }

    private static void stop(Process p) throws InterruptedException {
        p.destroy();
        assertThat(p.waitFor(20, TimeUnit.SECONDS)).as("stops on SIGTERM").isTrue();
    }

    /** Waits up to {@code seconds} for an authenticated status of {@code uav} passing {@code p}. */
    private static Optional<StatusReport> status(ControlSocket control, ControlCodec codec,
            long uav, Predicate<StatusReport> p, long seconds) throws Exception {
        byte[] buf = new byte[ControlProtocol.MAX_DATAGRAM_BYTES + 1];
        // What waited in the socket was said before now (by a UAV since restarted, maybe).
        while (control.receive(buf, 1).isPresent()) {
            continue;
        }
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(seconds);
        while (System.nanoTime() < deadline) {
            var r = control.receive(buf, 200);
            if (r.isPresent() && codec.decode(buf, 0, r.get().length())
                    instanceof ControlDecode.Decoded d && d.authenticated()
                    && d.envelope().senderId() == uav
                    && d.envelope().message() instanceof StatusReport s && p.test(s)) {
                return Optional.of(s);
            }
        }
        return Optional.empty();
    }

    private static DatagramSocket listener(int port) throws Exception {
        DatagramSocket s = new DatagramSocket(null);
        s.setReuseAddress(true);
        s.bind(new InetSocketAddress(port));
        s.setSoTimeout(200);
        return s;
    }

    /** Records {@code seconds} of {@code sender}'s beacons off the air. */
    private static List<byte[]> record(DatagramSocket air, long sender, long seconds)
            throws Exception {
        List<byte[]> out = new ArrayList<>();
        byte[] buf = new byte[2048];
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(seconds);
        while (System.nanoTime() < deadline) {
            DatagramPacket p = new DatagramPacket(buf, buf.length);
            try {
                air.receive(p);
            } catch (SocketTimeoutException e) {
                continue;
            }
            long id = java.nio.ByteBuffer.wrap(buf, 0, 8).order(java.nio.ByteOrder.LITTLE_ENDIAN)
                    .getLong();
            if (id == sender) {
                out.add(Arrays.copyOf(buf, p.getLength()));
            }
        }
        return out;
    }
}
