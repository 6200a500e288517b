package org.mbcap.sim.sitl;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.geo.GeoPoint;
import org.mbcap.mission.QgcWplWriter;
import org.mbcap.runtime.Clock;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.ScenarioLoader;
import org.mbcap.sim.scenario.UavSpec;
import org.mbcap.uav.UavMain;
import picocli.CommandLine;

/**
 * Issue 22, the deployment jar shown live: two jars (mbcap-uav's command line, in this JVM)
 * fly face to face, each against its in-process arducopter-4 copter (sysid 1 and 2), with
 * {@code --gcs} to one pymavlink ground station and {@code --tlog}. The ground station must
 * see both autopilots (their own frames, forwarded), each jar's neighbour as ADSB_VEHICLE
 * where it truly was, and each jar's state changes as STATUSTEXT in the order its own status
 * lines tell them; each jar's .tlog reads back with mavlogdump.py. At 4x: about 20 s.
 */
class LiveJarTest {

    private static final double SPEEDUP = 4;
    private static final Pattern STATE = Pattern.compile("protocol: (\\w+) -> (\\w+) ");

    private static final String SCENARIO = """
            {"name": "live-jars", "seed": 1, "protocol": "mbcap-e", "altitude": 20,
             "timeLimit": 300, "uavs": [
              {"id": 1, "speed": 10, "waypoints": [{"east": -100, "north": 0},
                                                   {"east": 100, "north": 0}]},
              {"id": 2, "speed": 10, "waypoints": [{"east": 100, "north": 0},
                                                   {"east": -100, "north": 0}]}]}
            """;

    @Test
    void groundStationSeesBothJarsTheirNeighbourAndTheirStates(@TempDir Path dir)
            throws Exception {
        Scenario s = ScenarioLoader.parse(dir.resolve("live-jars.json"), SCENARIO);
        List<HomeLocation> homes = new ArrayList<>();
        for (UavSpec u : s.uavs()) {
            GeoPoint h = u.mission().home().orElse(u.mission().items().get(0).position());
            homes.add(new HomeLocation(h.latitudeDeg(), h.longitudeDeg(), h.altitude(), 0));
        }
        int gcsPort = freeUdpPort();
        int beaconPort = freeUdpPort();
        PymavlinkPeer.python();
        CompletableFuture<PymavlinkPeer.Outcome> gcs = CompletableFuture.supplyAsync(() -> {
            try {
                return PymavlinkPeer.script("gcs_listen.py", 150, Integer.toString(gcsPort),
                        "140", "3");
            } catch (Exception e) {
                throw new IllegalStateException(e);
            }
        });
        Thread.sleep(1500);
        List<String> sitlLog = Collections.synchronizedList(new ArrayList<>());
        Path tlogs = dir.resolve("tlogs");
        List<StringWriter> outs = new ArrayList<>();
        List<Integer> codes = Collections.synchronizedList(new ArrayList<>());
        try (SitlServer server = SitlServer.start(new SitlOptions(2, homes, 0, SPEEDUP,
                InetAddress.getLoopbackAddress(), 0, sitlLog::add)
                .withFirmware(FirmwareProfile.ARDUCOPTER_4, 0), Clock.system())) {
            List<Thread> jars = new ArrayList<>();
            for (int i = 0; i < 2; i++) {
                UavSpec u = s.uavs().get(i);
                Path uav = Files.createDirectories(dir.resolve("uav" + u.id()));
                Path mission = uav.resolve("mission.waypoints");
                QgcWplWriter.write(u.mission(), mission);
                Path config = uav.resolve("uav.json");
                Files.writeString(config, "{\"plannedSpeed\": 10, \"startupTimeout\": 60}\n");
                String[] args = {"--fc", "tcp:127.0.0.1:" + server.port(i), "--mission",
                    mission.toString(), "--broadcast", "127.255.255.255:" + beaconPort,
                    "--id", Long.toString(u.id()), "--log", uav.resolve("log").toString(),
                    "--insecure", "--control-port", Integer.toString(freeUdpPort()),
                    "--config", config.toString(), "--autostart",
                    "--gcs", "udp:127.0.0.1:" + gcsPort, "--tlog", tlogs.toString()};
                StringWriter out = new StringWriter();
                outs.add(out);
                Thread t = new Thread(() -> {
                    CommandLine cmd = UavMain.commandLine();
                    cmd.setOut(new PrintWriter(out, true));
                    cmd.setErr(new PrintWriter(out, true));
                    codes.add(cmd.execute(args));
                }, "jar-" + u.id());
                t.start();
                jars.add(t);
            }
            for (Thread t : jars) {
                t.join(TimeUnit.SECONDS.toMillis(120));
            }
        }
        assertThat(codes).as("%s", outs).containsExactly(0, 0);
        PymavlinkPeer.Outcome o = gcs.get(60, TimeUnit.SECONDS);
        assertThat(o.exitCode()).as(o.output()).isZero();
        GroundStationLog gs = new GroundStationLog(o.output());

        for (int id = 1; id <= 2; id++) {
            int sys = id;
            String out = outs.get(id - 1).toString();
            assertThat(out).contains("live: ground stations udp:127.0.0.1:" + gcsPort);
            // The autopilot's own frames: its heartbeat, its positions, its parameter.
            assertThat(gs.lines).anyMatch(l -> l.kind().equals("HB") && l.sysid() == sys
                    && l.compid() == 1 && l.rest()[0].equals("2"));
            assertThat(gs.lines.stream().filter(l -> l.kind().equals("POS")
                    && l.sysid() == sys).count()).isGreaterThan(50);
            assertThat(gs.lines).as("WPNAV_SPEED through jar %d", sys).anyMatch(l -> l.kind()
                    .equals("PARAM") && l.sysid() == sys && l.rest()[0].equals("WPNAV_SPEED"));

            // The state changes, as the jar's status lines tell them, in that order.
            List<String> states = new ArrayList<>();
            Matcher m = STATE.matcher(out);
            while (m.find()) {
                states.add(m.group(2));
            }
            List<String> texts = gs.mbcapTexts(sys);
            System.out.println("jar " + id + ": states " + states + "; texts " + texts);
            assertThat(states).isNotEmpty();
            assertThat(texts).hasSameSizeAs(states);
            for (int i = 0; i < texts.size(); i++) {
                assertThat(texts.get(i)).startsWith(GroundStationLog.prefix(
                        org.mbcap.beacon.ProtocolState.valueOf(states.get(i))));
            }
            assertThat(texts.get(0)).isEqualTo("MBCAP: stand still, risk with UAV " + (3 - id));

            // The jar's telemetry log: the link both ways, MBCAP's own messages.
            try (var files = Files.list(tlogs)) {
                Path tlog = files.filter(f -> f.getFileName().toString().matches("uav-" + sys
                        + "-\\d{8}-\\d{6}\\.tlog")).findFirst().orElseThrow();
                PymavlinkPeer.Outcome dump = PymavlinkPeer.tool("mavlogdump.py", 60,
                        "--types", "HEARTBEAT,MISSION_ITEM_INT,ADSB_VEHICLE,STATUSTEXT",
                        tlog.toString());
                assertThat(dump.exitCode()).as(dump.output()).isZero();
                String first = texts.get(0);
                assertThat(dump.output().lines()).anyMatch(l -> l.contains("HEARTBEAT {"))
                        .anyMatch(l -> l.contains("MISSION_ITEM_INT {"))
                        .anyMatch(l -> l.contains("ADSB_VEHICLE {"))
                        .anyMatch(l -> l.contains("STATUSTEXT {") && l.contains(first));
            }
        }
        assertThat(gs.lines).filteredOn(l -> l.kind().equals("ADSB")).isNotEmpty()
                .allMatch(l -> l.compid() == 191 && (int) l.d(0) == 3 - l.sysid()
                        && l.rest()[7].equals("UAV" + (3 - l.sysid())));
        GroundStationLog.Errors e = gs.adsbErrors(0.7 / SPEEDUP + 0.05);
        System.out.println("jars: ADSB_VEHICLE vs true positions: " + e);
        assertThat(e.pairs()[1][2]).isGreaterThan(20);
        assertThat(e.pairs()[2][1]).isGreaterThan(20);
        assertThat(e.reports()).isGreaterThan(30);
        assertThat(e.p95()).as("95 %% of the reports within [m]").isLessThan(3.0);
        assertThat(e.max()).as("every report within [m]").isLessThan(6.0);
    }

    private static int freeUdpPort() throws Exception {
        try (DatagramSocket s = new DatagramSocket(new InetSocketAddress("127.0.0.1", 0))) {
            return s.getLocalPort();
        }
    }
}
