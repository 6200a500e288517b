package org.mbcap.sim.e2e;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.fail;

import com.fasterxml.jackson.databind.JsonNode;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.SocketTimeoutException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HexFormat;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.IntStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.BeaconTrailer;
import org.mbcap.control.Action;
import org.mbcap.control.ControlCodec;
import org.mbcap.control.ControlSocket;
import org.mbcap.control.FleetKey;
import org.mbcap.control.Target;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.mission.MissionItem;
import org.mbcap.runtime.Clock;
import org.mbcap.sim.run.RunOptions;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioLoader;
import org.mbcap.sim.run.Simulation;
import org.mbcap.sim.run.SimulationResult;
import org.mbcap.sim.scenario.UavSpec;
import org.mbcap.sim.sitl.SitlOptions;
import org.mbcap.sim.sitl.SitlServer;
import org.mbcap.sim.world.CollisionMonitor;

/**
 * Issue 23, attacks 1, 2, 7 and 8, as an attacker on the UAVs' Wi-Fi would make them: two
 * deployment jars ({@code java -Xmx64m}, a fleet key and nothing else: signatures are
 * required by default) fly face to face, each in its own network namespace against its own
 * virtual copter, while a third namespace without the key ({@link FloodMain}) broadcasts
 * {@value #DEFAULT_RATE} datagrams a second at their beacon and control ports: junk, forged
 * beacons under fresh ids, replays of what it heard, forged land commands, and a phantom of
 * the highest id hovering on UAV 1's path. Before issue 23 the jar ran out of memory within a
 * minute (or hung), and without {@code --require-auth} the phantom made UAV 1 stop.
 *
 * <p>The flood starts once both are ready on the ground and lasts {@code
 * -Dmbcap.flood.seconds} ({@value #DEFAULT_SECONDS} s by default: about {@value
 * #GROUND_SECONDS} s on the ground, then the whole flight); {@code -Dmbcap.flood.seconds=300}
 * is the five-minute soak of docs/security.md, {@code -Dmbcap.flood.rate} sets the rate, and
 * {@code -Dmbcap.uav.jar=PATH} flies another build. It prints the figures docs/security.md
 * quotes: heap after collections, beacon gaps sent and heard (p50, p99, max), CPU. Needs root.
 * About two minutes and more with a longer flood, so not a test of the suite (not *IT): run it
 * with {@code -Dit.test=FloodSoak} (docs/security.md); FloodIT is the suite's short variant.
 */
class FloodSoak {

    static final int DEFAULT_RATE = 100_000;
    static final int DEFAULT_SECONDS = 75;
    static final int GROUND_SECONDS = 10;
    private static final Path SCENARIO = Path.of("src/test/resources/e2e", "face-to-face.json");
    private static final long FLIGHT_SECONDS = 240;
    private static final Pattern GC = Pattern.compile("(\\d+)M->(\\d+)M\\((\\d+)M\\)");

    @Test
    @Timeout(value = 15, unit = TimeUnit.MINUTES)
    void twoJarsFloodedFromAThirdNamespaceStayUpHearOnlyEachOtherAndResolveTheirEncounter(
            @TempDir Path dir) throws Exception {
        int rate = Integer.getInteger("mbcap.flood.rate", DEFAULT_RATE);
        int seconds = Integer.getInteger("mbcap.flood.seconds", DEFAULT_SECONDS);
        int ground = Math.max(GROUND_SECONDS, seconds - (DEFAULT_SECONDS - GROUND_SECONDS));
        Scenario scenario = ScenarioLoader.load(SCENARIO);
        List<UavSpec> uavs = scenario.uavs();
        int n = uavs.size();
        SimulationResult fastTime = new Simulation(scenario, RunOptions.quiet()).run();

        FleetKey key = FleetKey.generate(new SecureRandom());
        Path keyFile = dir.resolve("fleet.key");
        key.write(keyFile, false);
        int beaconPort = UavJars.freeUdpPort();
        int controlPort = UavJars.freeUdpPort();
        long[] ids = IntStream.range(0, n).mapToLong(TestNetwork::macNumber).toArray();
        List<Process> jars = new ArrayList<>();
        List<Path> logDirs = new ArrayList<>();
        List<AutoCloseable> cleanups = new ArrayList<>();
        List<String> sitlLog = new CopyOnWriteArrayList<>();
        Figures f = new Figures();
        GroundTruth truth;
        List<List<JsonNode>> logs = new ArrayList<>();
        String out2;
        try (TestNetwork net = TestNetwork.create(n + 1);
                SitlServer sitl = SitlServer.start(new SitlOptions(n, UavJars.homes(uavs), 0,
                        1.0, InetAddress.getByName(net.bridgeAddress()), 0, sitlLog::add),
                        Clock.system());
                ControlSocket control = ControlSocket.open(
                        InetAddress.getByName(net.broadcastAddress()), controlPort)) {
            Disk disk = Disk.mount(dir.resolve("uav2/disk"));
            cleanups.add(disk::close);
            for (int i = 0; i < n; i++) {
                Path uav = Files.createDirectories(dir.resolve("uav" + (i + 1)));
                Path logFolder = i == 1 ? disk.root().resolve("flight") : uav.resolve("logs");
                logDirs.add(logFolder);
                jars.add(net.start(i, UavJars.floodedJar(uav, uavs.get(i), "tcp:"
                        + net.bridgeAddress() + ":" + sitl.port(i), net.broadcastAddress()
                        + ":" + beaconPort, scenario.protocol().label(), logFolder, keyFile,
                        controlPort), uav.resolve("jar.out")));
            }
            for (int i = 0; i < n; i++) {
                UavJars.awaitOutput(jars.get(i), dir.resolve("uav" + (i + 1) + "/jar.out"),
                        "ready: waiting for the start command", 120, "UAV " + (i + 1));
            }
            // What anyone on the Wi-Fi hears: real signed beacons and status, to replay.
            Path capture = dir.resolve("capture.txt");
            capture(net.broadcastAddress(), beaconPort, control, capture);
            UtmPoint phantom = onPath(uavs.get(0));
            Path floodStats = dir.resolve("flood.txt");
            String cp = System.getProperty("java.class.path");
            Process flood = net.start(n, List.of(UavJars.java(), "-Xmx256m", "-cp", cp,
                    FloodMain.class.getName(), net.broadcastAddress(),
                    Integer.toString(beaconPort), Integer.toString(controlPort),
                    Integer.toString(rate), Integer.toString(seconds), floodStats.toString(),
                    capture.toString(), Double.toString(phantom.x()),
                    Double.toString(phantom.y()), Double.toString(phantom.z())),
                    dir.resolve("flood.out"));
            long floodStart = System.nanoTime();
            CpuWatch cpu = CpuWatch.start(jars);
            cleanups.add(cpu);
            // Attack 3: UAV 2's log disk is full before it takes off.
            disk.fill();
            StatusWatch statuses = StatusWatch.start(control, key, ids[1]);
            cleanups.add(statuses);
            TimeUnit.SECONDS.sleep(ground);

            truth = GroundTruth.watch(sitl, ids);
            try (truth) {
                Companion companion = new Companion(control, key);
                companion.command(Action.SETUP, Target.everyUav(), ids);
                for (long id : ids) {
                    companion.command(Action.START, Target.uav(id), id);
                }
                // In flight: room again, then read-only, then writable with the folder gone.
                Thread disasters = disk.inFlight(logDirs.get(1));
                cleanups.add(disasters::interrupt);
                long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(FLIGHT_SECONDS);
                for (int i = 0; i < n; i++) {
                    if (!jars.get(i).waitFor(Math.max(0, deadline - System.nanoTime()),
                            TimeUnit.NANOSECONDS)) {
                        fail("UAV " + (i + 1) + " still flying after " + FLIGHT_SECONDS
                                + " s under the flood; it said:\n" + UavJars.read(dir.resolve(
                                        "uav" + (i + 1) + "/jar.out")));
                    }
                }
            }
            f.wall = (System.nanoTime() - floodStart) / 1e9;
            for (int i = 0; i < n; i++) {
                f.cpu[i] = cpu.share(i);
            }
            f.logFailingSeen = statuses.failing();
            f.logFineSeen = statuses.fine();
            if (!flood.waitFor(1, TimeUnit.SECONDS)) {
                f.floodCutShort = true;  // the flight ended first: the flood covered it whole
                flood.destroy();
                flood.waitFor(5, TimeUnit.SECONDS);
            }
            f.flood = UavJars.read(floodStats).strip();
            // Before the cleanups: UAV 2's logs are on the disk they unmount.
            for (int i = 0; i < n; i++) {
                logs.add(UavJars.events(logDirs.get(i).resolve("events.jsonl")));
                f.gc[i] = gc(dir.resolve("uav" + (i + 1) + "/gc.log"));
            }
            out2 = UavJars.read(dir.resolve("uav2/jar.out"));
        } finally {
            for (int k = cleanups.size() - 1; k >= 0; k--) {
                cleanups.get(k).close();
            }
        }

        CollisionMonitor monitor = truth.monitor();
        f.report(ids, logs, monitor, fastTime, seconds, rate);

        assertThat(f.flood).as("the flood ran").startsWith("sent=");
        for (int i = 0; i < n; i++) {
            String who = "UAV " + (i + 1);
            String out = UavJars.read(dir.resolve("uav" + (i + 1) + "/jar.out"));
            assertThat(jars.get(i).exitValue()).as("%s exit; it said:%n%s", who, out).isZero();
            assertThat(out).as(who).contains("stopped: landed and disarmed");
            // Attack 8: the last status line is bounded whatever the flood sent.
            String last = out.lines().filter(l -> l.startsWith("mbcap-uav: beacons: "))
                    .findFirst().orElseThrow();
            assertThat(last.length()).as("%s's beacons line", who).isLessThan(1000);

            List<JsonNode> log = logs.get(i);
            JsonNode stats = UavJars.named(log, "beacon_stats").get(0);
            // Attack 7: its own period held.
            assertThat(stats.get("sent_gap_p50_ms").asLong()).as(who).isBetween(195L, 210L);
            assertThat(stats.get("sent_gap_p99_ms").asLong()).as(who).isLessThan(300);
            // Attack 1 (and 2): only the real neighbour counts as heard, often enough to fly by.
            long other = ids[1 - i];
            List<JsonNode> from = UavJars.named(log, "beacons_from");
            assertThat(from).as("%s heard", who).extracting(e -> e.get("sender").asLong())
                    .containsExactly(other);
            assertThat(from.get(0).get("datagrams").asLong()).as("%s heard its neighbour", who)
                    .isGreaterThan(100);
            assertThat(UavJars.named(log, "beacons_from_others")).isEmpty();
            // Attack 2: the unsigned phantom never made it stop.
            assertThat(log).as("%s's states", who).noneMatch(e -> e.get("event").asText()
                    .equals("state") && e.get("other").asLong() == Long.MAX_VALUE);
            // Attack 8: refusals reported by reason, at a bounded rate.
            for (String reason : List.of("too_short", "unsigned", "bad_signature")) {
                assertThat(stats.has("rejected_" + reason)).as("%s rejected %s", who, reason)
                        .isTrue();
            }
            List<JsonNode> reports = UavJars.named(log, "beacon_rejected");
            assertThat(reports).as(who).isNotEmpty();
            assertThat(reports.size()).as("%s's refusal reports", who)
                    .isLessThanOrEqualTo(6 * ((int) f.wall / 10 + 2));
            // It ran in its 64 MB and never near the edge.
            assertThat(f.gc[i][1]).as("%s heap after collections [MB]", who).isLessThan(48);
        }
        // Attack 3: a full, read-only, then vanished log folder never blinded UAV 2.
        List<String> warnings = out2.lines().filter(l -> l.contains("warning: cannot write "))
                .toList();
        assertThat(warnings).as("UAV 2's log warnings").isNotEmpty();
        assertThat(warnings.size()).as("reported once a file and failure: %s", warnings)
                .isLessThanOrEqualTo(2 * 3 * 3);
        assertThat(out2).as("UAV 2 reports its logs back").contains(" is written again");
        assertThat(out2).doesNotContain("\tat ").doesNotContain("Exception");
        assertThat(f.logFailingSeen).as("statuses of UAV 2 saying its logs fail").isPositive();
        assertThat(f.logFineSeen).as("statuses of UAV 2 saying its logs are fine").isPositive();
        // The encounter: resolved with each other, at the usual separation.
        assertThat(truth.failure()).isNull();
        assertThat(monitor.events()).as("collisions by ground truth").isEmpty();
        assertThat(monitor.minSeparation()).isGreaterThan(5);
        assertThat(logs.get(0)).anyMatch(e -> e.get("event").asText().equals("state")
                && e.get("other").asLong() == ids[1]);
    }

    /** The phantom's place: the middle of the UAV's first leg, in the jar's UTM plane. */
    static UtmPoint onPath(UavSpec u) {
        GeoPoint home = u.mission().home().orElseThrow();
        UtmProjection utm = UtmProjection.forHome(home);
        List<GeoPoint> at = u.mission().items().stream().filter(MissionItem::hasCoordinates)
                .map(MissionItem::position).toList();
        GeoPoint a = at.get(0);
        GeoPoint b = at.get(at.size() - 1);
        UtmPoint pa = utm.toUtm(a);
        UtmPoint pb = utm.toUtm(b);
        return new UtmPoint((pa.x() + pb.x()) / 2, (pa.y() + pb.y()) / 2, a.altitude());
    }

    /** Records a few real beacons and control messages off the air for the attacker. */
    static void capture(String broadcast, int beaconPort, ControlSocket control,
            Path file) throws Exception {
        List<String> lines = new ArrayList<>();
        try (DatagramSocket s = new DatagramSocket(null)) {
            s.setReuseAddress(true);
            s.bind(new InetSocketAddress(beaconPort));
            s.setSoTimeout(200);
            byte[] buf = new byte[2048];
            long end = System.nanoTime() + 3_000_000_000L;
            while (System.nanoTime() < end) {
                DatagramPacket p = new DatagramPacket(buf, buf.length);
                try {
                    s.receive(p);
                } catch (SocketTimeoutException e) {
                    continue;
                }
                byte[] d = Arrays.copyOf(buf, p.getLength());
                if (d.length > BeaconCodec.HEADER_BYTES + BeaconTrailer.BYTES) {
                    lines.add("B " + HexFormat.of().formatHex(d));
                }
            }
        }
        byte[] buf = new byte[600];
        long end = System.nanoTime() + 3_000_000_000L;
        while (System.nanoTime() < end) {
            var r = control.receive(buf, 200);
            if (r.isPresent() && ControlCodec.peekType(buf, 0, r.get().length()).isPresent()) {
                lines.add("C " + HexFormat.of().formatHex(buf, 0, r.get().length()));
            }
        }
        Files.write(file, lines, StandardCharsets.US_ASCII);
        assertThat(lines).as("beacons and status heard before the flood")
                .anyMatch(l -> l.startsWith("B ")).anyMatch(l -> l.startsWith("C "));
    }


    /** Returns {collections, max heap after, max heap before, max committed} [MB] from -Xlog:gc. */
    static long[] gc(Path log) {
        long[] out = new long[4];
        for (String line : UavJars.read(log).split("\n")) {
            Matcher m = GC.matcher(line);
            if (m.find()) {
                out[0]++;
                out[1] = Math.max(out[1], Long.parseLong(m.group(2)));
                out[2] = Math.max(out[2], Long.parseLong(m.group(1)));
                out[3] = Math.max(out[3], Long.parseLong(m.group(3)));
            }
        }
        return out;
    }

    /** The figures docs/security.md quotes. */
    private static final class Figures {
        double wall;
        double[] cpu = new double[2];
        long[][] gc = new long[2][];
        String flood = "";
        boolean floodCutShort;
        long logFailingSeen;
        long logFineSeen;

        void report(long[] ids, List<List<JsonNode>> logs, CollisionMonitor monitor,
                SimulationResult fastTime, int seconds, int rate) {
            StringBuilder b = new StringBuilder(String.format(Locale.ROOT,
                    "flood: %d datagrams/s asked for %d s (%s%s); %.1f s from the flood's start "
                            + "to the last landing; minimum separation %.2f m (fast time "
                            + "%.2f m), %d collision events%n", rate, seconds, flood,
                    floodCutShort ? ", stopped at the last landing" : "", wall,
                    monitor.minSeparation(), fastTime.minSeparation(),
                    monitor.events().size()));
            for (int i = 0; i < ids.length; i++) {
                List<JsonNode> log = logs.get(i);
                List<JsonNode> stats = UavJars.named(log, "beacon_stats");
                JsonNode s = stats.isEmpty() ? null : stats.get(0);
                List<JsonNode> from = UavJars.named(log, "beacons_from");
                b.append(String.format(Locale.ROOT, "  UAV %d: heap after GC max %d MB "
                        + "(before %d MB, committed %d MB, %d collections); CPU %.0f %% of a "
                        + "core; sent %s beacons, gaps p50/p99/max %s/%s/%s ms; heard ", i + 1,
                        gc[i][1], gc[i][2], gc[i][3], gc[i][0], 100 * cpu[i],
                        s == null ? "?" : s.get("sent").asText(), field(s, "sent_gap_p50_ms"),
                        field(s, "sent_gap_p99_ms"), field(s, "sent_gap_max_ms")));
                for (JsonNode e : from) {
                    b.append(String.format(Locale.ROOT, "%d from %d (gaps p50/p99/max "
                            + "%d/%d/%d ms) ", e.get("datagrams").asLong(),
                            e.get("sender").asLong(), e.get("gap_p50_ms").asLong(),
                            e.get("gap_p99_ms").asLong(), e.get("gap_max_ms").asLong()));
                }
                b.append("; rejected");
                if (s != null) {
                    s.fieldNames().forEachRemaining(name -> {
                        if (name.startsWith("rejected_")) {
                            b.append(' ').append(name.substring(9)).append('=')
                                    .append(s.get(name).asLong());
                        }
                    });
                }
                b.append(String.format(Locale.ROOT, "; %d refusal reports%n",
                        UavJars.named(log, "beacon_rejected").size()));
                if (i == 1) {
                    b.append(String.format(Locale.ROOT, "  UAV 2's log disk: %d statuses with "
                            + "its logs failing, %d fine%n", logFailingSeen, logFineSeen));
                }
            }
            System.out.print(b);
        }

        private static String field(JsonNode n, String name) {
            return n == null || !n.has(name) ? "?" : n.get(name).asText();
        }
    }
}
