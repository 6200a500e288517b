package org.mbcap.companion;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import java.net.InetAddress;
import java.nio.file.Path;
import java.time.InstantSource;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.control.Action;
import org.mbcap.control.Command;
import org.mbcap.control.ControlCodec;
import org.mbcap.control.ControlSecurity;
import org.mbcap.control.ControlSocket;
import org.mbcap.control.Envelope;
import org.mbcap.control.FleetKey;
import org.mbcap.control.Target;

/**
 * The pilot's flow against a real-time simulation of three UAVs over real UDP on loopback
 * (issue 6, "What must be shown"): discover lists all three; a command signed with another
 * fleet's key and one older than the time window are rejected and change nothing; setup and
 * start --all start them; status shows the protocol states changing in the encounter of 1 and
 * 3; recover --id 2 leaves UAV 2 in LOITER with the protocol stopped while 1 and 3 carry on;
 * land --all lands every UAV and each acknowledges.
 */
class FleetFlowTest {

    private static Cli.Result cli(SimFleet sim, Path key, String... args) {
        String[] all = new String[args.length + 4];
        System.arraycopy(args, 0, all, 0, args.length);
        all[args.length] = "--fleet-key";
        all[args.length + 1] = key.toString();
        all[args.length + 2] = "--port";
        all[args.length + 3] = String.valueOf(sim.port());
        return Cli.run(all);
    }

    private static Map<Long, JsonNode> acks(Cli.Result r) {
        Map<Long, JsonNode> byId = new HashMap<>();
        r.json().get("acks").forEach(a -> byId.put(a.get("id").asLong(), a));
        return byId;
    }

    @Test
    void discoverStartWatchRecoverAndLandThreeUavs(@TempDir Path dir) throws Exception {
        Path key = dir.resolve("fleet.key");
        Path other = dir.resolve("other.key");
        assertThat(Cli.run("keygen", key.toString()).code()).isZero();
        assertThat(Cli.run("keygen", other.toString()).code()).isZero();
        try (ControlLog log = new ControlLog();
                SimFleet sim = SimFleet.start(key, dir.resolve("out"), "--wait-start")) {
            // discover lists all three, waiting on the ground for setup.
            Cli.Result found = null;
            for (int i = 0; i < 10 && (found == null || found.code() != 0); i++) {
                found = cli(sim, key, "discover", "--json", "--listen", "1.5");
            }
            assertThat(found.code()).as(found.toString()).isEqualTo(ExitCodes.OK);
            JsonNode uavs = found.json().get("uavs");
            assertThat(uavs).extracting(u -> u.get("id").asLong()).containsExactly(1L, 2L, 3L);
            assertThat(uavs).extracting(u -> u.get("state").asText())
                    .containsOnly("CONFIGURING");
            Cli.Result table = null;
            for (int i = 0; i < 5 && (table == null || !table.out().contains("3 UAV(s)")); i++) {
                table = cli(sim, key, "discover", "--listen", "1.2");  // again if one was missed
            }
            assertThat(table.out()).contains("3 UAV(s) heard.").contains("MBCAP-e");

            // Another fleet's key: nobody answers (nor is heard), and nothing changes.
            Cli.Result forged = cli(sim, other, "setup", "--all", "--timeout", "1");
            assertThat(forged.code()).as(forged.toString()).isEqualTo(ExitCodes.NO_ANSWER);
            assertThat(forged.err()).contains("WRONG_KEY");
            // A command signed with the right key but sent 60 s ago: rejected as stale.
            sendStale(sim.port(), FleetKey.read(key), Action.SETUP);
            Thread.sleep(300);
            Map<Long, JsonNode> ground = sim.statuses(key);
            assertThat(ground).hasSize(3);
            ground.values().forEach(u -> {
                assertThat(u.get("state").asText()).isEqualTo("CONFIGURING");
                assertThat(u.get("dropped").asLong()).isGreaterThanOrEqualTo(2);
            });
            for (long id = 1; id <= 3; id++) {
                assertThat(log.containing("UAV " + id + ":", "WRONG_KEY")).isNotEmpty();
                assertThat(log.containing("UAV " + id + ":", "STALE", "ago")).isNotEmpty();
            }

            // setup and start --all: every UAV confirms.
            Cli.Result setup = cli(sim, key, "setup", "--all", "--json");
            assertThat(setup.code()).as(setup.toString()).isEqualTo(ExitCodes.OK);
            assertThat(acks(setup)).containsOnlyKeys(1L, 2L, 3L);
            Cli.Result start = cli(sim, key, "start", "--all");
            assertThat(start.code()).as(start.toString()).isEqualTo(ExitCodes.OK);
            assertThat(start.out()).contains("start all: 3 done, 0 refused, 0 did not answer")
                    .contains("UAV 1").contains("UAV 2").contains("UAV 3");

            // status --watch: the protocol states of 1 and 3 change as they meet.
            Map<Long, Set<String>> seen = new HashMap<>();
            Map<Long, Set<Long>> avoided = new HashMap<>();
            for (int round = 0; round < 10 && !(changed(seen, 1) && changed(seen, 3)); round++) {
                Cli.Result watch = cli(sim, key, "status", "--watch", "--for", "3.2", "--json");
                assertThat(watch.code()).as(watch.toString()).isEqualTo(ExitCodes.OK);
                List<JsonNode> frames = watch.jsonLines();
                assertThat(frames).hasSizeGreaterThanOrEqualTo(2);
                for (JsonNode f : frames) {
                    f.get("uavs").forEach(u -> {
                        long id = u.get("id").asLong();
                        seen.computeIfAbsent(id, k -> new HashSet<>())
                                .add(u.get("protocolState").asText());
                        avoided.computeIfAbsent(id, k -> new HashSet<>())
                                .add(u.get("idAvoiding").asLong());
                    });
                }
            }
            assertThat(seen.get(1L)).as("UAV 1's states").contains("NORMAL").hasSizeGreaterThan(1);
            assertThat(seen.get(3L)).as("UAV 3's states").contains("NORMAL").hasSizeGreaterThan(1);
            assertThat(avoided.get(1L)).contains(3L);
            assertThat(avoided.get(3L)).contains(1L);
            assertThat(seen.get(2L)).containsOnly("NORMAL");
            Cli.Result live = cli(sim, key, "status", "--watch", "--for", "1.5");
            assertThat(live.out()).contains("\u001b[H\u001b[2J").contains("status --watch")
                    .contains("flying");

            // recover --id 2: UAV 2 in LOITER, protocol stopped; 1 and 3 carry on.
            Cli.Result recover = cli(sim, key, "recover", "--id", "2");
            assertThat(recover.code()).as(recover.toString()).isEqualTo(ExitCodes.OK);
            assertThat(recover.out()).contains("recover UAV 2: 1 done").contains("LOITER");
            // They carry on: each poll finds 2 recovered and 1 and 3 under the protocol, until
            // 1 or 3 has moved on or changed protocol state.
            Map<Long, JsonNode> before = sim.statuses(key);
            boolean carriedOn = false;
            for (int poll = 0; poll < 12 && !carriedOn; poll++) {
                Map<Long, JsonNode> s = sim.statuses(key);
                assertThat(s.get(2L).get("mode").asText()).isEqualTo("LOITER");
                assertThat(s.get(2L).get("protocolActivity").asText()).isEqualTo("STOPPED");
                assertThat(s.get(2L).get("state").asText()).isEqualTo("FLYING");
                for (long id : new long[] {1, 3}) {
                    assertThat(s.get(id).get("protocolActivity").asText()).isEqualTo("ACTIVE");
                    assertThat(s.get(id).get("state").asText()).isEqualTo("FLYING");
                    assertThat(s.get(id).get("mode").asText()).isNotEqualTo("LOITER");
                    carriedOn |= moved(before.get(id), s.get(id)) > 5 || !before.get(id)
                            .get("protocolState").equals(s.get(id).get("protocolState"));
                }
            }
            assertThat(carriedOn).as("1 and 3 moved on or changed state").isTrue();

            // land --all: each UAV acknowledges, and they land.
            Cli.Result land = cli(sim, key, "land", "--all", "--json");
            assertThat(land.code()).as(land.toString()).isEqualTo(ExitCodes.OK);
            Map<Long, JsonNode> landAcks = acks(land);
            assertThat(landAcks).containsOnlyKeys(1L, 2L, 3L);
            landAcks.values().forEach(a -> {
                assertThat(a.get("outcome").asText()).isEqualTo("DONE");
                assertThat(a.get("detail").asText()).contains("landing");
            });
            SimFleet.Ended ended = sim.await(40);
            assertThat(ended.code()).as(ended.err()).isZero();
            assertThat(ended.out()).contains("All UAVs on the ground")
                    .contains("Collisions: 0 soft (< 5 m), 0 hard (< 4 m)")
                    .contains("Control protocol on UDP port " + sim.port())
                    .contains("fleet key " + FleetKey.read(key).idHex());
        }
    }

    private static boolean changed(Map<Long, Set<String>> seen, long id) {
        return seen.getOrDefault(id, Set.of()).size() > 1;
    }

    private static double moved(JsonNode a, JsonNode b) {
        double dx = a.get("utm").get("easting").asDouble()
                - b.get("utm").get("easting").asDouble();
        double dy = a.get("utm").get("northing").asDouble()
                - b.get("utm").get("northing").asDouble();
        return Math.hypot(dx, dy);
    }

    /** Broadcasts {@code action} for every UAV, rightly signed but dated 60 s ago. */
    static void sendStale(int port, FleetKey key, Action action) throws Exception {
        ControlCodec codec = new ControlCodec(ControlSecurity.signed(key));
        long now = InstantSource.system().millis();
        byte[] bytes = codec.encode(new Envelope(424242, now * 1000, now - 60_000,
                new Command(99, action, Target.everyUav())));
        try (ControlSocket s = ControlSocket.open(InetAddress.getByName("127.255.255.255"),
                port)) {
            s.broadcast(bytes, 0, bytes.length);
        }
    }
}
