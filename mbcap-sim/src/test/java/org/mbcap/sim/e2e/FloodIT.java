package org.mbcap.sim.e2e;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import java.net.InetAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import java.util.stream.IntStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.control.ControlSocket;
import org.mbcap.control.FleetKey;
import org.mbcap.geo.UtmPoint;
import org.mbcap.runtime.Clock;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioLoader;
import org.mbcap.sim.scenario.UavSpec;
import org.mbcap.sim.sitl.SitlOptions;
import org.mbcap.sim.sitl.SitlServer;

/**
 * The suite's short variant of {@link FloodSoak} (issue 23, attacks 1, 2, 7 and 8): two
 * deployment jars ({@code java -Xmx64m}, a fleet key and nothing else), each in its own network
 * namespace, ready on the ground and beaconing to each other, while a third namespace without
 * the key floods their beacon and control ports for {@value #SECONDS} s with the mix of {@link
 * FloodMain} (junk, forged beacons under fresh ids, replays, forged land commands, an unsigned
 * phantom). Each must stay up in its 64 MB, keep its 200 ms period, hear only its real
 * neighbour, and report its refusals by reason at a bounded rate. Before issue 23 a jar ran out
 * of memory within a minute of such a flood (or hung). About a minute; needs root. The flight
 * under a flood, the log-disk disasters and the five-minute soak are {@link FloodSoak}'s.
 */
class FloodIT {

    static final int SECONDS = 15;
    static final int RATE = 100_000;
    private static final Path SCENARIO = Path.of("src/test/resources/e2e", "face-to-face.json");

    @Test
    @Timeout(value = 4, unit = TimeUnit.MINUTES)
    void twoJarsOnTheGroundFloodedFromAThirdNamespaceStayUpAndHearOnlyEachOther(
            @TempDir Path dir) throws Exception {
        Scenario scenario = ScenarioLoader.load(SCENARIO);
        List<UavSpec> uavs = scenario.uavs();
        int n = uavs.size();
        FleetKey key = FleetKey.generate(new SecureRandom());
        Path keyFile = dir.resolve("fleet.key");
        key.write(keyFile, false);
        int beaconPort = UavJars.freeUdpPort();
        int controlPort = UavJars.freeUdpPort();
        long[] ids = IntStream.range(0, n).mapToLong(TestNetwork::macNumber).toArray();
        List<Process> jars = new ArrayList<>();
        List<String> sitlLog = new CopyOnWriteArrayList<>();
        double[] cpu = new double[n];
        String flood;
        try (TestNetwork net = TestNetwork.create(n + 1);
                SitlServer sitl = SitlServer.start(new SitlOptions(n, UavJars.homes(uavs), 0,
                        1.0, InetAddress.getByName(net.bridgeAddress()), 0, sitlLog::add),
                        Clock.system());
                ControlSocket control = ControlSocket.open(
                        InetAddress.getByName(net.broadcastAddress()), controlPort)) {
            for (int i = 0; i < n; i++) {
                Path uav = Files.createDirectories(dir.resolve("uav" + (i + 1)));
                jars.add(net.start(i, UavJars.floodedJar(uav, uavs.get(i), "tcp:"
                        + net.bridgeAddress() + ":" + sitl.port(i), net.broadcastAddress()
                        + ":" + beaconPort, scenario.protocol().label(), uav.resolve("logs"),
                        keyFile, controlPort), uav.resolve("jar.out")));
            }
            for (int i = 0; i < n; i++) {
                UavJars.awaitOutput(jars.get(i), dir.resolve("uav" + (i + 1) + "/jar.out"),
                        "ready: waiting for the start command", 120, "UAV " + (i + 1));
            }
            Path capture = dir.resolve("capture.txt");
            FloodSoak.capture(net.broadcastAddress(), beaconPort, control, capture);
            UtmPoint phantom = FloodSoak.onPath(uavs.get(0));
            Path floodStats = dir.resolve("flood.txt");
            Process attacker = net.start(n, List.of(UavJars.java(), "-Xmx256m", "-cp",
                    System.getProperty("java.class.path"), FloodMain.class.getName(),
                    net.broadcastAddress(), Integer.toString(beaconPort),
                    Integer.toString(controlPort), Integer.toString(RATE),
                    Integer.toString(SECONDS), floodStats.toString(), capture.toString(),
                    Double.toString(phantom.x()), Double.toString(phantom.y()),
                    Double.toString(phantom.z())), dir.resolve("flood.out"));
            try (CpuWatch watch = CpuWatch.start(jars)) {
                assertThat(attacker.waitFor(SECONDS + 30, TimeUnit.SECONDS))
                        .as("the flood ended").isTrue();
                for (int i = 0; i < n; i++) {
                    cpu[i] = watch.share(i);
                }
            }
            flood = UavJars.read(floodStats).strip();
            for (int i = 0; i < n; i++) {
                assertThat(jars.get(i).isAlive()).as("UAV %d up after the flood; it said:%n%s",
                        i + 1, UavJars.read(dir.resolve("uav" + (i + 1) + "/jar.out")))
                        .isTrue();
            }
            for (Process p : jars) {
                p.destroy();
            }
            for (int i = 0; i < n; i++) {
                assertThat(jars.get(i).waitFor(20, TimeUnit.SECONDS)).as("UAV %d stops on "
                        + "SIGTERM", i + 1).isTrue();
            }
        }

        assertThat(flood).as("the flood ran").startsWith("sent=");
        StringBuilder figures = new StringBuilder(String.format(Locale.ROOT,
                "flood on the ground: %d datagrams/s asked for %d s (%s)%n", RATE, SECONDS,
                flood));
        for (int i = 0; i < n; i++) {
            String who = "UAV " + (i + 1);
            String out = UavJars.read(dir.resolve("uav" + (i + 1) + "/jar.out"));
            assertThat(out).as(who).contains("mbcap-uav: stopped: ").doesNotContain("\tat ");
            String last = out.lines().filter(l -> l.startsWith("mbcap-uav: beacons: "))
                    .findFirst().orElseThrow();
            assertThat(last.length()).as("%s's beacons line", who).isLessThan(1000);
            List<JsonNode> log = UavJars.events(dir.resolve("uav" + (i + 1)
                    + "/logs/events.jsonl"));
            JsonNode stats = UavJars.named(log, "beacon_stats").get(0);
            assertThat(stats.get("sent_gap_p50_ms").asLong()).as(who).isBetween(195L, 210L);
            assertThat(stats.get("sent_gap_p99_ms").asLong()).as(who).isLessThan(300);
            List<JsonNode> from = UavJars.named(log, "beacons_from");
            assertThat(from).as("%s heard", who).extracting(e -> e.get("sender").asLong())
                    .containsExactly(ids[1 - i]);
            assertThat(from.get(0).get("datagrams").asLong()).as("%s heard its neighbour", who)
                    .isGreaterThan(50);
            for (String reason : List.of("too_short", "unsigned", "bad_signature")) {
                assertThat(stats.has("rejected_" + reason)).as("%s rejected %s", who, reason)
                        .isTrue();
            }
            assertThat(UavJars.named(log, "beacon_rejected").size()).as("%s's refusal reports",
                    who).isPositive().isLessThanOrEqualTo(6 * 20);
            long[] gc = FloodSoak.gc(dir.resolve("uav" + (i + 1) + "/gc.log"));
            assertThat(gc[1]).as("%s heap after collections [MB]", who).isLessThan(48);
            figures.append(String.format(Locale.ROOT, "  %s: heap after GC max %d MB (%d "
                    + "collections); CPU %.0f %% of a core; sent gaps p50/p99/max %s/%s/%s ms; "
                    + "heard %s from its neighbour (gaps p99 %s ms); %s%n", who, gc[1], gc[0],
                    100 * cpu[i], stats.get("sent_gap_p50_ms").asText(),
                    stats.get("sent_gap_p99_ms").asText(), stats.get("sent_gap_max_ms").asText(),
                    from.get(0).get("datagrams").asText(), from.get(0).get("gap_p99_ms").asText(),
                    last.substring(last.indexOf(';') + 2)));
        }
        System.out.print(figures);
    }
}
