package org.mbcap.companion;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.net.InetAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.time.InstantSource;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.control.Ack;
import org.mbcap.control.Action;
import org.mbcap.control.Command;
import org.mbcap.control.ControlCodec;
import org.mbcap.control.ControlDecode;
import org.mbcap.control.ControlInbox;
import org.mbcap.control.ControlProtocol;
import org.mbcap.control.ControlSecurity;
import org.mbcap.control.ControlSocket;
import org.mbcap.control.FleetKey;
import org.mbcap.control.MessageType;

/**
 * Against a real-time simulation of three UAVs over real UDP on loopback: a companion process
 * killed mid-flight changes nothing (the UAVs fly their missions and resolve their encounter
 * under the protocol), and a replay of a captured valid {@code hold} is rejected and changes
 * nothing (issue 6, "What must be shown").
 */
class ReplayAndQuitTest {

    private static Cli.Result cli(int port, Path key, String... args) {
        String[] all = Arrays.copyOf(args, args.length + 4);
        all[args.length] = "--fleet-key";
        all[args.length + 1] = key.toString();
        all[args.length + 2] = "--port";
        all[args.length + 3] = String.valueOf(port);
        return Cli.run(all);
    }

    @Test
    void aKilledCompanionAndAReplayedHoldChangeNothing(@TempDir Path dir) throws Exception {
        Path key = dir.resolve("fleet.key");
        assertThat(Cli.run("keygen", key.toString()).code()).isZero();
        FleetKey fleetKey = FleetKey.read(key);
        ControlCodec codec = new ControlCodec(ControlSecurity.signed(fleetKey));
        try (ControlLog log = new ControlLog();
                SimFleet sim = SimFleet.start(key, dir.resolve("out"), "--wait-start");
                ControlSocket sniffer = ControlSocket.open(InetAddress.getByName(
                        "127.255.255.255"), sim.port())) {
            int port = sim.port();
            List<byte[]> holds = new CopyOnWriteArrayList<>();
            Thread sniff = new Thread(() -> capture(sniffer, codec, Action.HOLD, holds),
                    "sniffer");
            sniff.setDaemon(true);
            sniff.start();
            Cli.Result setup = null;
            for (int i = 0; i < 10 && (setup == null || setup.code() != 0); i++) {
                setup = cli(port, key, "setup", "--all");
            }
            assertThat(setup.out()).contains("setup all: 3 done");
            assertThat(cli(port, key, "start", "--all").out()).contains("start all: 3 done");

            // A companion process watching the fleet, killed mid-flight.
            Process watcher = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin",
                    "java").toString(), "-cp", System.getProperty("java.class.path"),
                    Main.class.getName(), "status", "--watch", "--fleet-key", key.toString(),
                    "--port", String.valueOf(port)).redirectErrorStream(true).start();
            // A watcher that never shows "flying" would block readLine forever: killed after
            // 60 s, its output ends and the assertion below fails instead of the build hanging.
            CompletableFuture.delayedExecutor(60, TimeUnit.SECONDS)
                    .execute(watcher::destroyForcibly);
            try (BufferedReader r = new BufferedReader(new InputStreamReader(
                    watcher.getInputStream(), StandardCharsets.UTF_8))) {
                String line;
                boolean sawFlying = false;
                while (!sawFlying && (line = r.readLine()) != null) {
                    sawFlying = line.contains("flying");
                }
                assertThat(sawFlying).as("the watcher's table").isTrue();
            }
            watcher.destroyForcibly();
            assertThat(watcher.waitFor(10, TimeUnit.SECONDS)).isTrue();
            assertThat(sim.running()).isTrue();

            // hold --id 2 (captured on the air), then resume --id 2.
            Cli.Result hold = cli(port, key, "hold", "--id", "2");
            assertThat(hold.code()).as(hold.toString()).isEqualTo(ExitCodes.OK);
            Map<Long, JsonNode> held = sim.statuses(key);
            assertThat(held.get(2L).get("protocolActivity").asText()).isEqualTo("PAUSED");
            assertThat(held.get(2L).get("mode").asText()).isEqualTo("BRAKE");
            Cli.Result resume = cli(port, key, "resume", "--id", "2");
            assertThat(resume.code()).as(resume.toString()).isEqualTo(ExitCodes.OK);
            assertThat(resume.out()).contains("resumed");
            assertThat(holds).as("the hold heard on the air").isNotEmpty();
            long droppedBefore = sim.statuses(key).get(2L).get("dropped").asLong();

            // Replay the captured hold: rejected, no ack, UAV 2 flies on.
            byte[] replay = holds.get(0);
            long requestId = ((Command) ((ControlDecode.Decoded) codec.decode(replay))
                    .envelope().message()).requestId();
            ControlInbox acks = new ControlInbox("test", codec, Set.of(MessageType.ACK),
                    InstantSource.system());
            List<Ack> answers = new CopyOnWriteArrayList<>();
            try (ControlSocket listen = ControlSocket.open(InetAddress.getByName(
                    "127.255.255.255"), port)) {
                byte[] buf = new byte[ControlProtocol.MAX_DATAGRAM_BYTES + 1];
                sniffer.broadcast(replay, 0, replay.length);
                long end = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(1500);
                while (System.nanoTime() < end) {
                    var got = listen.receive(buf, 100);
                    if (got.isPresent()) {
                        acks.accept(buf, 0, got.get().length()).ifPresent(e -> {
                            if (e.message() instanceof Ack a && a.requestId() == requestId) {
                                answers.add(a);
                            }
                        });
                    }
                }
            }
            assertThat(answers).as("acks to the replayed hold").isEmpty();
            Map<Long, JsonNode> after = sim.statuses(key);
            assertThat(after.get(2L).get("protocolActivity").asText()).isEqualTo("ACTIVE");
            assertThat(after.get(2L).get("mode").asText()).isEqualTo("AUTO");
            assertThat(after.get(2L).get("dropped").asLong()).isGreaterThan(droppedBefore);
            assertThat(log.containing("UAV 2:", "REPLAYED")).isNotEmpty();

            // Nobody commands them any more: they finish their missions under the protocol.
            SimFleet.Ended ended = sim.await(80);
            assertThat(ended.code()).as(ended.err()).isZero();
            assertThat(ended.out()).contains("All UAVs finished")
                    .contains("Collisions: 0 soft (< 5 m), 0 hard (< 4 m)")
                    .containsPattern("UAV 1: finished in [0-9.]+ s; Normal > Stand still")
                    .containsPattern("UAV 3: finished in [0-9.]+ s; Normal > Stand still")
                    .contains("UAV 2: finished in");
        }
    }

    /** Keeps a copy of every command datagram for {@code action} heard on the air. */
    private static void capture(ControlSocket s, ControlCodec codec, Action action,
            List<byte[]> into) {
        byte[] buf = new byte[ControlProtocol.MAX_DATAGRAM_BYTES + 1];
        while (!s.isClosed()) {
            try {
                var got = s.receive(buf, 200);
                if (got.isPresent() && ControlCodec.peekType(buf, 0, got.get().length())
                        .filter(t -> t == MessageType.COMMAND).isPresent()) {
                    byte[] copy = Arrays.copyOf(buf, got.get().length());
                    if (codec.decode(copy) instanceof ControlDecode.Decoded d
                            && d.envelope().message() instanceof Command c
                            && c.action() == action) {
                        into.add(copy);
                    }
                }
            } catch (java.io.IOException e) {
                return;
            }
        }
    }
}
