package org.mbcap.sim.e2e;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.fail;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import java.util.stream.IntStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.control.Action;
import org.mbcap.control.ControlSocket;
import org.mbcap.control.FleetKey;
import org.mbcap.control.Target;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.PlanarGeometry;
import org.mbcap.geo.UtmPoint;
import org.mbcap.mission.MissionCommand;
import org.mbcap.mission.MissionItem;
import org.mbcap.mission.QgcWplWriter;
import org.mbcap.runtime.Clock;
import org.mbcap.sim.run.RunOptions;
import org.mbcap.sim.run.Simulation;
import org.mbcap.sim.run.SimulationResult;
import org.mbcap.sim.scenario.Protocol;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioLoader;
import org.mbcap.sim.scenario.UavSpec;
import org.mbcap.sim.sitl.FirmwareProfile;
import org.mbcap.sim.sitl.HomeLocation;
import org.mbcap.sim.sitl.SitlCopter;
import org.mbcap.sim.sitl.SitlOptions;
import org.mbcap.sim.sitl.SitlServer;
import org.mbcap.sim.sitl.VehicleState;
import org.mbcap.sim.world.CollisionMonitor;

/**
 * End to end over a real network (issue 5): three network namespaces on a bridge, each a UAV
 * host running the deployment jar ({@code java -Xmx64m -jar mbcap-uav.jar}, id from its MAC,
 * signed beacons required) against its own virtual copter of a {@link SitlServer} listening on
 * the bridge, beaconing by real UDP broadcast to the bridge's network. UAVs 1 and 3 meet face
 * to face while UAV 2 crosses their line ({@code e2e/face-to-face-and-crossing.json}); a
 * companion starts them over the control protocol, UAV 2 at its start delay. The copters' true
 * positions, not the UAVs' telemetry, decide whether they collided. About two minutes of wall
 * time; needs root (CI runs as root) and fails, never skips, without it.
 */
class NetnsEndToEndIT {

    private static final Path SCENARIO = Path.of("src/test/resources/e2e",
            "face-to-face-and-crossing.json");
    private static final Path UAV_JAR = Path.of("..", "mbcap-uav", "target", "mbcap-uav.jar");
    private static final long READY_SECONDS = 120;
    private static final long FLIGHT_SECONDS = 300;
    private static final double LANDED_AT_END_METRES = 5;
    private static final ObjectMapper JSON = new ObjectMapper();

    @Test
    @Timeout(value = 10, unit = TimeUnit.MINUTES)
    void threeUavJarsInThreeNamespacesResolveAFaceToFaceAndACrossingOverRealBroadcast(
            @TempDir Path dir) throws Exception {
        long wallStart = System.nanoTime();
        Path jar = uavJar();
        Scenario scenario = ScenarioLoader.load(SCENARIO);
        List<UavSpec> uavs = scenario.uavs();
        int n = uavs.size();

        // The layout is a real encounter: flown blind (fast time) it collides.
        SimulationResult blind = new Simulation(scenario.withProtocol(Protocol.NONE),
                RunOptions.quiet()).run();
        assertThat(blind.collisionsWithoutLanding(CollisionMonitor.Severity.HARD))
                .as("without a protocol the layout collides").isPositive();

        FleetKey key = FleetKey.generate(new SecureRandom());
        Path keyFile = dir.resolve("fleet.key");
        key.write(keyFile, false);
        int beaconPort = freeUdpPort();
        int controlPort = freeUdpPort();
        long[] ids = IntStream.range(0, n).mapToLong(TestNetwork::macNumber).toArray();
        List<String> sitlLog = new CopyOnWriteArrayList<>();
        List<Process> jars = new ArrayList<>();
        GroundTruth truth;
        List<VehicleState> finalStates = new ArrayList<>();
        List<Double> offEnd = new ArrayList<>();
        try (TestNetwork net = TestNetwork.create(n);
                // ArduCopter 3.5.7's start-up (MAVLink1, the boot's silence, arming refused
                // until the EKF has a position), ten times quicker than measured.
                SitlServer sitl = SitlServer.start(new SitlOptions(n, homes(uavs), 0, 1.0,
                        InetAddress.getByName(net.bridgeAddress()), 0, sitlLog::add)
                        .withFirmware(FirmwareProfile.ARDUCOPTER_3_5, 0.1), Clock.system());
                ControlSocket control = ControlSocket.open(
                        InetAddress.getByName(net.broadcastAddress()), controlPort)) {
            for (int i = 0; i < n; i++) {
                Path uav = Files.createDirectories(dir.resolve("uav" + (i + 1)));
                Path mission = uav.resolve("mission.waypoints");
                QgcWplWriter.write(uavs.get(i).mission(), mission);
                Path config = uav.resolve("uav.json");
                Files.writeString(config, String.format(Locale.ROOT,
                        "{\"plannedSpeed\": %.1f, \"startupTimeout\": 60}%n",
                        uavs.get(i).speed()));
                jars.add(net.start(i, List.of(javaBinary(), "-Xmx64m",
                        "-XX:+ExitOnOutOfMemoryError", "-jar", jar.toString(),
                        "--fc", "tcp:" + net.bridgeAddress() + ":" + sitl.port(i),
                        "--mission", mission.toString(),
                        "--broadcast", net.broadcastAddress() + ":" + beaconPort,
                        "--id", "auto", "--protocol", scenario.protocol().label(),
                        "--log", uav.resolve("logs").toString(),
                        "--fleet-key", keyFile.toString(), "--require-auth",
                        "--control-port", Integer.toString(controlPort),
                        "--config", config.toString()), uav.resolve("jar.out")));
            }
            awaitReady(dir, jars);

            truth = GroundTruth.watch(sitl, ids);
            try (truth) {
                Companion companion = new Companion(control, key);
                companion.command(Action.SETUP, Target.everyUav(), ids);
                long t0 = System.nanoTime();
                List<Integer> order = IntStream.range(0, n).boxed().sorted(Comparator
                        .comparingDouble(i -> uavs.get(i).startDelay())).toList();
                for (int i : order) {
                    long due = t0 + Math.round(uavs.get(i).startDelay() * 1e9);
                    TimeUnit.NANOSECONDS.sleep(Math.max(0, due - System.nanoTime()));
                    companion.command(Action.START, Target.uav(ids[i]), ids[i]);
                }
                awaitExit(dir, jars, t0);
            }
            for (int i = 0; i < n; i++) {
                SitlCopter c = sitl.copter(i);
                finalStates.add(c.state());
                UtmPoint end = sitl.geoFrame().toPlane(lastWaypoint(uavs.get(i)));
                UtmPoint at = c.truePosition();
                offEnd.add(PlanarGeometry.hypot(at.x() - end.x(), at.y() - end.y()));
            }
        }
        double wall = (System.nanoTime() - wallStart) / 1e9;

        List<List<JsonNode>> logs = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            logs.add(events(dir.resolve("uav" + (i + 1)).resolve("logs/events.jsonl")));
        }
        CollisionMonitor monitor = truth.monitor();
        report(wall, ids, truth, monitor, logs, offEnd);

        for (int i = 0; i < n; i++) {
            String out = read(dir.resolve("uav" + (i + 1)).resolve("jar.out"));
            assertThat(jars.get(i).exitValue()).as("UAV %d exit; it said:%n%s", i + 1, out)
                    .isZero();
            assertThat(out).as("UAV %d", i + 1).contains("stopped: landed and disarmed");
            JsonNode run = JSON.readTree(dir.resolve("uav" + (i + 1))
                    .resolve("logs/run.json").toFile());
            assertThat(run.get("uav").asLong()).as("id from the namespace's MAC")
                    .isEqualTo(ids[i]);
            assertThat(run.get("idSource").asText()).isEqualTo("mac");
        }

        // Ground truth: no collision, soft or hard, landing or not; everyone flew to its end.
        assertThat(truth.failure()).isNull();
        assertThat(truth.samples()).isGreaterThan(600);
        assertThat(monitor.events()).as("collisions by ground truth").isEmpty();
        assertThat(monitor.minSeparation()).isGreaterThan(5);
        for (int i = 0; i < n; i++) {
            assertThat(finalStates.get(i).armed()).as("UAV %d disarmed", i + 1).isFalse();
            assertThat(finalStates.get(i).landed()).as("UAV %d landed", i + 1).isTrue();
            assertThat(offEnd.get(i)).as("UAV %d landed at its last waypoint [m]", i + 1)
                    .isLessThan(LANDED_AT_END_METRES);
        }

        // The beacons crossed the namespaces: everyone heard both others, all signed right.
        for (int i = 0; i < n; i++) {
            Map<Long, Long> heard = heardFrom(logs.get(i));
            List<Long> others = new ArrayList<>();
            for (int j = 0; j < n; j++) {
                if (j != i) {
                    others.add(ids[j]);
                }
            }
            assertThat(heard.keySet()).as("UAV %d heard", i + 1)
                    .containsExactlyInAnyOrderElementsOf(others);
            assertThat(heard.values()).as("UAV %d heard", i + 1)
                    .allMatch(count -> count >= 100);
            JsonNode stats = only(logs.get(i), "beacon_stats");
            assertThat(stats.get("rejected").asLong()).as("UAV %d rejected", i + 1).isZero();
            assertThat(stats.get("stored").asLong()).isGreaterThanOrEqualTo(200);
        }

        // And the protocol acted on them: UAVs 1 and 3 resolved their face-to-face together.
        assertThat(involving(logs.get(0), ids[2])).as("UAV 1's states with UAV 3")
                .isNotEmpty();
        assertThat(involving(logs.get(2), ids[0])).as("UAV 3's states with UAV 1")
                .isNotEmpty();
        assertThat(risks(logs.get(0), ids[2]) + risks(logs.get(2), ids[0]))
                .as("risks between UAVs 1 and 3").isPositive();
    }

    private static void report(double wall, long[] ids, GroundTruth truth,
            CollisionMonitor monitor, List<List<JsonNode>> logs, List<Double> offEnd) {
        StringBuilder b = new StringBuilder(String.format(Locale.ROOT,
                "netns end-to-end: %.1f s wall time; ground truth %d samples: %d collision "
                        + "events, minimum separation %.2f m%n", wall, truth.samples(),
                monitor.events().size(), monitor.minSeparation()));
        for (int i = 0; i < ids.length; i++) {
            List<JsonNode> log = logs.get(i);
            Map<String, Long> heard = new TreeMap<>();
            heardFrom(log).forEach((id, count) -> heard.put("UAV " + (index(ids, id) + 1),
                    count));
            List<String> states = new ArrayList<>();
            for (JsonNode e : log) {
                if (e.get("event").asText().equals("state")) {
                    states.add(e.get("to").asText() + "(" + name(ids, e.get("other").asLong())
                            + ")");
                }
            }
            long risks = log.stream().filter(e -> e.get("event").asText().equals("risk"))
                    .count();
            b.append(String.format(Locale.ROOT, "  UAV %d (id %d): AUTO at %.1f s, closest "
                    + "%.2f m, landed %.2f m from its end; %d risks; states %s; beacons "
                    + "heard %s%n", i + 1, ids[i], truth.autoAt(i), monitor.minSeparationOf(i),
                    offEnd.get(i), risks, states, heard));
        }
        System.out.print(b);
    }

    private static Path uavJar() {
        Path jar = UAV_JAR.toAbsolutePath().normalize();
        if (!Files.isRegularFile(jar)) {
            fail("the deployment jar " + jar + " is missing: `./mvnw -B verify` packages "
                    + "mbcap-uav before mbcap-sim's tests; alone, build it with `./mvnw -B -o "
                    + "-pl mbcap-uav -am package -DskipTests`");
        }
        return jar;
    }

    private static List<HomeLocation> homes(List<UavSpec> uavs) {
        List<HomeLocation> homes = new ArrayList<>();
        for (UavSpec u : uavs) {
            GeoPoint h = u.mission().home().orElseThrow();
            homes.add(new HomeLocation(h.latitudeDeg(), h.longitudeDeg(), h.altitude(), 0));
        }
        return homes;
    }

    private static GeoPoint lastWaypoint(UavSpec u) {
        List<MissionItem> items = u.mission().items();
        for (int k = items.size() - 1; k >= 0; k--) {
            if (items.get(k).command() == MissionCommand.WAYPOINT) {
                return items.get(k).position();
            }
        }
        throw new IllegalStateException("no waypoint in UAV " + u.id() + "'s mission");
    }

    private static void awaitReady(Path dir, List<Process> jars) throws Exception {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(READY_SECONDS);
        for (int i = 0; i < jars.size(); i++) {
            Path out = dir.resolve("uav" + (i + 1)).resolve("jar.out");
            while (!read(out).contains("ready: waiting for the start command")) {
                if (!jars.get(i).isAlive() || System.nanoTime() > deadline) {
                    fail("UAV " + (i + 1) + " did not get ready; it said:\n" + read(out));
                }
                Thread.sleep(100);
            }
        }
    }

    private static void awaitExit(Path dir, List<Process> jars, long t0) throws Exception {
        long deadline = t0 + TimeUnit.SECONDS.toNanos(FLIGHT_SECONDS);
        for (int i = 0; i < jars.size(); i++) {
            long left = deadline - System.nanoTime();
            if (!jars.get(i).waitFor(Math.max(0, left), TimeUnit.NANOSECONDS)) {
                fail("UAV " + (i + 1) + " still flying after " + FLIGHT_SECONDS + " s; it "
                        + "said:\n" + read(dir.resolve("uav" + (i + 1)).resolve("jar.out")));
            }
        }
    }

    private static Map<Long, Long> heardFrom(List<JsonNode> log) {
        Map<Long, Long> heard = new TreeMap<>();
        for (JsonNode e : log) {
            if (e.get("event").asText().equals("beacons_from")) {
                heard.put(e.get("sender").asLong(), e.get("datagrams").asLong());
            }
        }
        return heard;
    }

    private static List<JsonNode> involving(List<JsonNode> log, long other) {
        return log.stream().filter(e -> e.get("event").asText().equals("state")
                && e.get("other").asLong() == other).toList();
    }

    private static long risks(List<JsonNode> log, long other) {
        return log.stream().filter(e -> e.get("event").asText().equals("risk")
                && e.get("other").asLong() == other).count();
    }

    private static JsonNode only(List<JsonNode> log, String event) {
        List<JsonNode> found = log.stream().filter(e -> e.get("event").asText().equals(event))
                .toList();
        assertThat(found).as(event).hasSize(1);
        return found.get(0);
    }

    private static int index(long[] ids, long id) {
        for (int i = 0; i < ids.length; i++) {
            if (ids[i] == id) {
                return i;
            }
        }
        return -1;
    }

    private static String name(long[] ids, long id) {
        int i = index(ids, id);
        return i < 0 ? "-" : "UAV " + (i + 1);
    }

    private static List<JsonNode> events(Path file) throws IOException {
        List<JsonNode> out = new ArrayList<>();
        for (String line : Files.readAllLines(file, StandardCharsets.UTF_8)) {
            out.add(JSON.readTree(line));
        }
        return out;
    }

    private static String javaBinary() {
        return Path.of(System.getProperty("java.home"), "bin", "java").toString();
    }

    private static int freeUdpPort() throws IOException {
        try (DatagramSocket s = new DatagramSocket(0)) {
            return s.getLocalPort();
        }
    }

    private static String read(Path file) {
        try {
            return Files.readString(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            return "";
        }
    }
}
