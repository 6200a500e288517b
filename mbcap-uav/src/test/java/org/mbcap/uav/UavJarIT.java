package org.mbcap.uav;

import java.net.InetAddress;
import java.security.SecureRandom;
import java.util.Optional;
import org.mbcap.beacon.BeaconVerifier;
import org.mbcap.control.Ack;
import org.mbcap.control.Action;
import org.mbcap.control.Command;
import org.mbcap.control.ControlCodec;
import org.mbcap.control.ControlDecode;
import org.mbcap.control.ControlProtocol;
import org.mbcap.control.ControlSecurity;
import org.mbcap.control.ControlSocket;
import org.mbcap.control.Envelope;
import org.mbcap.control.FleetKey;
import org.mbcap.control.Outcome;
import org.mbcap.control.StatusReport;
import org.mbcap.control.Target;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetSocketAddress;
import java.net.SocketTimeoutException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.DecodeResult;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.uav.mavlink.TestVehicle;
import org.mbcap.uav.peer.ScriptedVehicle;

/**
 * The deployment jar as a Raspberry Pi runs it ({@code java -Xmx64m -jar mbcap-uav.jar}), a
 * separate process against the pymavlink vehicle acting as ArduCopter over TCP, beaconing by
 * real UDP broadcast on loopback, stopped with SIGTERM like systemd does.
 */
class UavJarIT {

    private static final String HOME = "39.482594,-0.346265,20.0";
    private static final long UAV_ID = 4242;

    private ScriptedVehicle vehicle;
    private Process jar;
    private final List<byte[]> beacons = new CopyOnWriteArrayList<>();

    @AfterEach
    void stop() throws InterruptedException {
        if (jar != null && jar.isAlive()) {
            jar.destroyForcibly().waitFor(5, TimeUnit.SECONDS);
        }
        if (vehicle != null) {
            vehicle.close();
        }
    }

    private static Path jarFile() {
        Path jar = ScriptedVehicle.moduleDir().resolve("target/mbcap-uav.jar");
        assertThat(jar).as("the shaded jar (built by package)").exists();
        return jar;
    }

    private static ProcessBuilder java(Path dir, String... args) {
        List<String> cmd = new ArrayList<>(List.of(
                Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Xmx64m", "-XX:+ExitOnOutOfMemoryError", "-jar", jarFile().toString()));
        cmd.addAll(List.of(args));
        return new ProcessBuilder(cmd).directory(dir.toFile())
                .redirectErrorStream(true).redirectOutput(dir.resolve("jar.out").toFile());
    }

    @Test
    void theJarUploadsTheMissionBeaconsWritesItsLogsAsItGoesAndClosesThemOnSigterm(
            @TempDir Path dir) throws Exception {
        int fcPort = ScriptedVehicle.freeTcpPort();
        int beaconPort = ScriptedVehicle.freeUdpPort();
        vehicle = ScriptedVehicle.start("tcpin:127.0.0.1:" + fcPort, HOME);
        Path mission = ScriptedVehicle.moduleDir()
                .resolveSibling("scenarios/examples/missions/quad.waypoints");
        Path logs = dir.resolve("logs");
        FleetKey key = FleetKey.generate(new SecureRandom());
        Path keyFile = dir.resolve("fleet.key");
        key.write(keyFile, false);
        int controlPort = ScriptedVehicle.freeUdpPort();
        try (DatagramSocket listener = beaconListener(beaconPort);
                ControlSocket companion = ControlSocket.open(
                        InetAddress.getByName("127.255.255.255"), controlPort)) {
            jar = java(dir, "--fc", "tcp:127.0.0.1:" + fcPort, "--mission", mission.toString(),
                    "--broadcast", "127.255.255.255:" + beaconPort, "--id",
                    Long.toString(UAV_ID), "--protocol", "mbcap-e", "--log", logs.toString(),
                    "--fleet-key", keyFile.toString(), "--require-auth", "--control-port",
                    Integer.toString(controlPort)).start();
            Thread beaconReader = readBeacons(listener);
            assertThat(TestVehicle.await(30, () -> out(dir).contains("flight controller link "
                    + "up"))).as(out(dir)).isTrue();
            long linkUpAt = System.nanoTime();

            // The mission goes up as ArduCopter asks for it (MISSION_REQUEST, 8 items).
            assertThat(vehicle.awaitEvent("uploaded 8 plain_requests 8 int_requests 0", 30))
                    .as("upload seen by pymavlink; jar says: %s", out(dir)).isPresent();
            assertThat(TestVehicle.await(20, () -> out(dir).contains("ready: waiting for the "
                    + "start command"))).as(out(dir)).isTrue();
            // The peer's line comes through its stdout reader, which may lag the jar's output.
            assertThat(vehicle.awaitEvent("gcs_heartbeat 255 6", 10)).isPresent();
            assertThat(vehicle.events("gcs_heartbeat 255 6")).hasSize(1);

            // Written while it runs, not held in a buffer: the upload and the first samples.
            assertThat(TestVehicle.await(5, () -> lines(logs.resolve("path.csv")).size() >= 6))
                    .isTrue();
            List<String> live = lines(logs.resolve("events.jsonl"));
            assertThat(live).anyMatch(l -> l.contains("\"event\":\"mission_uploaded\""));
            assertThat(live).anyMatch(l -> l.contains("\"event\":\"mission_verified\","
                    + "\"same\":true"));

            // Real UDP broadcast beacons from our id, in the wire format, signed with the
            // fleet's beacon key (docs/security.md).
            assertThat(TestVehicle.await(5, () -> !beacons.isEmpty())).as("beacons").isTrue();
            BeaconCodec codec = new BeaconCodec(MbcapParams.preset("mbcap-e").pointEncoding());
            DecodeResult first = codec.decode(beacons.get(0));
            assertThat(first).isInstanceOf(DecodeResult.Decoded.class);
            assertThat(((DecodeResult.Decoded) first).beacon().senderId()).isEqualTo(UAV_ID);
            byte[] signed = beacons.get(0);
            assertThat(new BeaconVerifier(codec, List.of(key.beaconKey()), true)
                    .check(signed, 0, signed.length)).as("signed beacon").isNull();

            // It answers the control protocol: authenticated status, and a signed setup is
            // acknowledged (the companion's part, issue 6).
            ControlCodec control = new ControlCodec(ControlSecurity.signed(key));
            assertThat(awaitMessage(companion, control, m -> m.envelope().senderId() == UAV_ID
                    && m.envelope().message() instanceof StatusReport && m.authenticated()))
                    .as("status from the jar").isTrue();
            byte[] setup = control.encode(new Envelope(1, 1, System.currentTimeMillis(),
                    new Command(77, Action.SETUP, Target.uav(UAV_ID))));
            companion.broadcast(setup, 0, setup.length);
            assertThat(awaitMessage(companion, control, m -> m.envelope().message()
                    instanceof Ack a && a.requestId() == 77 && a.outcome() == Outcome.DONE))
                    .as("setup acknowledged; jar says: %s", out(dir)).isTrue();

            // Once the link is steady (five heartbeats in a row, 1 Hz here; before that a
            // boot gap of a real autopilot is tolerated) the flight controller falls silent
            // for 5 s: the jar reports the lost link (no heartbeat for 3 s) and carries on
            // once it is back.
            long steadyAt = linkUpAt + TimeUnit.SECONDS.toNanos(6);
            Thread.sleep(Math.max(0, (steadyAt - System.nanoTime()) / 1_000_000));
            vehicle.send("silent 5");
            assertThat(TestVehicle.await(8, () -> out(dir).contains("flight controller link "
                    + "LOST: no heartbeat for 3."))).as(out(dir)).isTrue();
            assertThat(TestVehicle.await(8, () -> linkEvents(logs).equals(List.of("link_up",
                    "link_lost", "link_up")))).as("%s", linkEvents(logs)).isTrue();

            jar.destroy();  // SIGTERM
            assertThat(jar.waitFor(15, TimeUnit.SECONDS)).as("exits on SIGTERM").isTrue();
            assertThat(jar.exitValue()).isEqualTo(143);
            beaconReader.interrupt();
        }
        assertThat(out(dir)).contains("stopped: stopped by a signal");

        // The logs are complete and parse: every line, up to the shutdown record.
        ObjectMapper json = new ObjectMapper();
        List<JsonNode> events = new ArrayList<>();
        for (String line : lines(logs.resolve("events.jsonl"))) {
            events.add(json.readTree(line));
        }
        assertThat(events.get(0).get("event").asText()).isEqualTo("start");
        assertThat(events.get(events.size() - 1).get("event").asText()).isEqualTo("shutdown");
        assertThat(events).allMatch(e -> e.get("uav").asLong() == UAV_ID);
        assertThat(events).anyMatch(e -> e.get("event").asText().equals("link_up"));
        JsonNode uploaded = events.stream().filter(e -> e.get("event").asText()
                .equals("mission_uploaded")).findFirst().orElseThrow();
        assertThat(uploaded.get("items").asInt()).isEqualTo(8);
        assertThat(uploaded.get("mission_requests").asInt()).isEqualTo(8);
        JsonNode stats = events.stream().filter(e -> e.get("event").asText()
                .equals("link_stats")).findFirst().orElseThrow();
        assertThat(stats.get("heartbeats").asInt()).isGreaterThanOrEqualTo(2);
        assertThat(stats.get("link_losses").asInt()).isEqualTo(1);
        assertThat(events.stream().map(e -> e.get("event").asText())
                .filter(e -> e.equals("link_up") || e.equals("link_lost")).toList())
                .containsExactly("link_up", "link_lost", "link_up");
        // Alone on the network: it heard its own broadcasts back and nobody else.
        JsonNode radio = events.stream().filter(e -> e.get("event").asText()
                .equals("beacon_stats")).findFirst().orElseThrow();
        assertThat(radio.get("sent").asLong()).isPositive();
        assertThat(radio.get("own").asLong()).isPositive();
        assertThat(events).noneMatch(e -> e.get("event").asText().equals("beacons_from"));
        assertThat(out(dir)).containsPattern("beacons: \\d+ sent \\(gaps p50 \\d+ ms, p99 \\d+ "
                + "ms, max \\d+ ms\\); heard nobody");

        List<String> path = lines(logs.resolve("path.csv"));
        assertThat(path.get(0)).isEqualTo(FlightRecorder.PATH_HEADER);
        assertThat(path.size()).isGreaterThan(6);
        for (String row : path.subList(1, path.size())) {
            String[] f = row.split(",", -1);
            assertThat(f).as(row).hasSize(10);
            for (int i = 0; i < 7; i++) {
                Double.parseDouble(f[i]);
            }
            assertThat(f[7]).isEqualTo("STABILIZE");
        }
        JsonNode run = json.readTree(logs.resolve("run.json").toFile());
        assertThat(run.get("uav").asLong()).isEqualTo(UAV_ID);
        assertThat(run.get("protocol").isObject()).isTrue();
    }

    private static Path quadMission() {
        return ScriptedVehicle.moduleDir().resolveSibling(
                "scenarios/examples/missions/quad.waypoints");
    }

    private ProcessBuilder autostart(Path dir, int fcPort, String... more) {
        List<String> args = new ArrayList<>(List.of("--fc", "tcp:127.0.0.1:" + fcPort,
                "--mission", quadMission().toString(), "--broadcast", "127.255.255.255:"
                        + freeUdp(), "--id", Long.toString(UAV_ID), "--log",
                dir.resolve("logs").toString(), "--insecure", "--control-port",
                Integer.toString(freeUdp()), "--autostart"));
        args.addAll(List.of(more));
        return java(dir, args.toArray(String[]::new));
    }

    private static int freeUdp() {
        try {
            return ScriptedVehicle.freeUdpPort();
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    /**
     * Issue 17 §1, 6, 7: a starting autopilot refuses the first arms ("PreArm: Need 3D Fix");
     * the jar tries again, shows why, takes off, sends the planned speed once AUTO has
     * started (refused before it by ArduCopter 4.x), flies the mission, lands, and closes its
     * logs cleanly, path.csv complete. About 40 s.
     */
    @Test
    void aFullFlightWaitsThroughPreArmRefusalsAndEndsCleanly(@TempDir Path dir)
            throws Exception {
        int fcPort = ScriptedVehicle.freeTcpPort();
        vehicle = ScriptedVehicle.start("tcpin:127.0.0.1:" + fcPort, HOME);
        vehicle.send("prearm 3 PreArm: Need 3D Fix");
        vehicle.send("ekf 831");
        assertThat(vehicle.awaitEvent("ekf 831", 5)).isPresent();
        jar = autostart(dir, fcPort).start();
        assertThat(jar.waitFor(150, TimeUnit.SECONDS)).as(out(dir)).isTrue();
        assertThat(jar.exitValue()).as(out(dir)).isEqualTo(ExitCodes.OK);

        assertThat(vehicle.events("arm_refused")).hasSize(3);
        assertThat(vehicle.events("armed True")).hasSize(1);
        assertThat(vehicle.events("speed")).isNotEmpty()
                .allMatch(e -> e.equals("speed 5.0 0 AUTO"));
        assertThat(vehicle.events("landed_disarmed")).hasSize(1);
        // Never a disarm from the jar (the copter disarmed itself on the ground).
        assertThat(vehicle.events("armed False")).isEmpty();
        String said = out(dir);
        assertThat(said).contains("mbcap-uav: waiting for the autopilot: PreArm: Need 3D Fix (")
                .contains("mbcap-uav: landed and disarmed").contains("(exit 0)")
                .doesNotContain("ClosedByInterrupt").doesNotContain("cannot write")
                .doesNotContain("cannot close the logs").doesNotContain("Exception");

        Path logs = dir.resolve("logs");
        ObjectMapper json = new ObjectMapper();
        List<JsonNode> events = new ArrayList<>();
        for (String line : lines(logs.resolve("events.jsonl"))) {
            events.add(json.readTree(line));
        }
        assertThat(events).anyMatch(e -> e.get("event").asText().equals("statustext")
                && e.get("text").asText().equals("PreArm: Need 3D Fix"));
        JsonNode last = events.get(events.size() - 1);
        assertThat(last.get("event").asText()).isEqualTo("shutdown");
        assertThat(last.get("exit_code").asInt()).isZero();
        List<String> path = lines(logs.resolve("path.csv"));
        for (String row : path.subList(1, path.size())) {
            assertThat(row.split(",", -1)).as(row).hasSize(10);
        }
        assertThat(path.get(path.size() - 1)).contains(",false,");
        assertThat(path).anyMatch(r -> r.contains(",AUTO,true,"));
    }

    /**
     * Issue 17 §6: a flight controller that reboots in flight is reported as that, and the
     * jar exits 6, not "landed and disarmed (exit 0)". About 25 s.
     */
    @Test
    void aRebootInFlightIsReportedAndExitsSix(@TempDir Path dir) throws Exception {
        int fcPort = ScriptedVehicle.freeTcpPort();
        vehicle = ScriptedVehicle.start("tcpin:127.0.0.1:" + fcPort, HOME);
        vehicle.send("ekf 831");
        assertThat(vehicle.awaitEvent("ekf 831", 5)).isPresent();
        jar = autostart(dir, fcPort).start();
        assertThat(TestVehicle.await(60, () -> out(dir).contains("flying the mission in AUTO")))
                .as(out(dir)).isTrue();
        Thread.sleep(2000);  // a few SYSTEM_TIMEs of the flight
        vehicle.send("reboot");
        assertThat(jar.waitFor(60, TimeUnit.SECONDS)).as(out(dir)).isTrue();
        assertThat(jar.exitValue()).as(out(dir)).isEqualTo(ExitCodes.FLIGHT_FAILED);
        assertThat(out(dir)).contains("the flight controller REBOOTED")
                .contains("mbcap-uav: the flight controller rebooted in flight")
                .contains("(exit 6)").doesNotContain("landed and disarmed");
        assertThat(String.join("\n", lines(dir.resolve("logs").resolve("events.jsonl"))))
                .contains("\"event\":\"fc_rebooted\"").contains("\"event\":\"flight_failed\"");
    }

    /**
     * Issue 17 §3: against a SITL whose clock runs 3x the wall (as with --speedup), the jar's
     * times follow the flight controller's clock (SYSTEM_TIME), not the wall, and it says so.
     */
    @Test
    void theJarsTimesFollowTheFlightControllersClock(@TempDir Path dir) throws Exception {
        int fcPort = ScriptedVehicle.freeTcpPort();
        vehicle = ScriptedVehicle.start("tcpin:127.0.0.1:" + fcPort, HOME, 3.0);
        jar = java(dir, "--fc", "tcp:127.0.0.1:" + fcPort, "--mission",
                quadMission().toString(), "--broadcast", "127.255.255.255:" + freeUdp(),
                "--id", Long.toString(UAV_ID), "--log", dir.resolve("logs").toString(),
                "--insecure", "--control-port", Integer.toString(freeUdp())).start();
        assertThat(TestVehicle.await(30, () -> out(dir).contains("ready: waiting for the "
                + "start command"))).as(out(dir)).isTrue();
        long wall0 = System.nanoTime();
        Thread.sleep(8000);  // SYSTEM_TIME at 1 Hz: the rate is measured
        double wall = (System.nanoTime() - wall0) / 1e9;
        jar.destroy();
        assertThat(jar.waitFor(15, TimeUnit.SECONDS)).isTrue();

        ObjectMapper json = new ObjectMapper();
        List<JsonNode> events = new ArrayList<>();
        for (String line : lines(dir.resolve("logs").resolve("events.jsonl"))) {
            events.add(json.readTree(line));
        }
        JsonNode stats = events.stream().filter(e -> e.get("event").asText()
                .equals("link_stats")).findFirst().orElseThrow();
        assertThat(stats.get("fc_clock_rate").asDouble()).as("%s", stats)
                .isCloseTo(3.0, within(0.3));
        // From the ready line to the shutdown: about 3x the wall seconds slept, not 1x.
        double ready = events.stream().filter(e -> e.get("event").asText().equals("ready"))
                .findFirst().orElseThrow().get("t").asDouble();
        double end = events.get(events.size() - 1).get("t").asDouble();
        assertThat(end - ready).as("vehicle s over %.1f wall s", wall).isGreaterThan(2 * wall);
        assertThat(out(dir)).contains("the flight controller's clock ran at ");
    }

    /**
     * Issue 17 §5: --autostart on a copter already flying its mission is refused before
     * anything is sent to it: no upload, no mode change, no take-off, no disarm. Exit 5.
     */
    @Test
    void aCopterAlreadyFlyingIsRefusedAndLeftAlone(@TempDir Path dir) throws Exception {
        int fcPort = ScriptedVehicle.freeTcpPort();
        vehicle = ScriptedVehicle.start("tcpin:127.0.0.1:" + fcPort, HOME);
        vehicle.send("fly 30 3");
        assertThat(vehicle.awaitEvent("flying", 5)).isPresent();
        jar = autostart(dir, fcPort).start();
        assertThat(jar.waitFor(60, TimeUnit.SECONDS)).as(out(dir)).isTrue();
        assertThat(jar.exitValue()).as(out(dir)).isEqualTo(ExitCodes.PREFLIGHT_REFUSED);
        assertThat(out(dir)).contains("mbcap-uav: refused to start: the copter is armed "
                + "already (mode AUTO): land and disarm it first").contains("(exit 5)");
        assertThat(vehicle.events("upload_count")).isEmpty();
        assertThat(vehicle.events("mode")).isEmpty();
        assertThat(vehicle.events("takeoff")).isEmpty();
        assertThat(vehicle.events("armed")).isEmpty();
        assertThat(vehicle.events("speed")).isEmpty();
    }

    /**
     * Issue 17 §5: a Valencia mission for a flight controller whose home is at CMAC (another
     * continent) is refused before the upload, and flown only with --force.
     */
    @Test
    void aMissionFarFromHomeIsRefusedUnlessForced(@TempDir Path dir) throws Exception {
        int fcPort = ScriptedVehicle.freeTcpPort();  // home on another continent
        vehicle = ScriptedVehicle.start("tcpin:127.0.0.1:" + fcPort, "-35.363261,149.165230,584");
        Path first = Files.createDirectories(dir.resolve("first"));
        jar = autostart(first, fcPort).start();
        assertThat(jar.waitFor(60, TimeUnit.SECONDS)).as(out(first)).isTrue();
        assertThat(jar.exitValue()).as(out(first)).isEqualTo(ExitCodes.PREFLIGHT_REFUSED);
        assertThat(out(first)).containsPattern("mbcap-uav: refused to start: the mission's "
                + "first waypoint \\(39\\.482594, -0\\.346265\\) is 17\\d{3} km from the flight "
                + "controller's home \\(-35\\.363261, 149\\.165230\\), more than the 1000 m "
                + "allowed").contains("(--force flies it anyway)");
        assertThat(vehicle.events("upload_count")).isEmpty();
        vehicle.close();

        // A home 5 km north of the mission: refused as well, and flown with --force.
        fcPort = ScriptedVehicle.freeTcpPort();
        vehicle = ScriptedVehicle.start("tcpin:127.0.0.1:" + fcPort, "39.527594,-0.346265,20");
        Path forced = Files.createDirectories(dir.resolve("forced"));
        jar = autostart(forced, fcPort, "--force").start();
        assertThat(vehicle.awaitEvent("upload_count", 30)).as(out(forced)).isPresent();
        assertThat(out(forced)).contains("mbcap-uav: warning (--force): the mission's first "
                + "waypoint (39.482594, -0.346265) is 5004 m from the flight controller's home");
        jar.destroy();
        assertThat(jar.waitFor(15, TimeUnit.SECONDS)).isTrue();
    }

    @Test
    void aBadFcOrAMissingMissionFailsAtStartWithOneLine(@TempDir Path dir) throws Exception {
        Path mission = ScriptedVehicle.moduleDir()
                .resolveSibling("scenarios/examples/missions/quad.waypoints");
        Process p = java(dir, "--fc", "tcp:nowhere", "--mission", mission.toString(), "--id",
                "7", "--log", dir.resolve("l").toString()).start();
        assertThat(p.waitFor(30, TimeUnit.SECONDS)).isTrue();
        assertThat(p.exitValue()).isEqualTo(ExitCodes.USAGE);
        List<String> out = lines(dir.resolve("jar.out"));
        assertThat(out).hasSize(1);
        assertThat(out.get(0)).startsWith("mbcap-uav: ").contains("tcp:nowhere");

        p = java(dir, "--fc", "tcp:127.0.0.1:5760", "--mission", dir.resolve("none.waypoints")
                .toString(), "--id", "7", "--insecure").start();
        assertThat(p.waitFor(30, TimeUnit.SECONDS)).isTrue();
        assertThat(p.exitValue()).isEqualTo(ExitCodes.BAD_INPUT);
        out = lines(dir.resolve("jar.out"));
        assertThat(out).hasSize(1);
        assertThat(out.get(0)).startsWith("mbcap-uav: --mission").contains("none.waypoints");

        // Without a fleet key a UAV refuses to run unless told --insecure (issue 6).
        p = java(dir, "--fc", "tcp:127.0.0.1:5760", "--mission", mission.toString(), "--id",
                "7").start();
        assertThat(p.waitFor(30, TimeUnit.SECONDS)).isTrue();
        assertThat(p.exitValue()).isEqualTo(ExitCodes.USAGE);
        out = lines(dir.resolve("jar.out"));
        assertThat(out).hasSize(1);
        assertThat(out.get(0)).contains("no fleet key").contains("--insecure");
    }

    /** Waits up to 10 s for a control message that {@code wanted} accepts. */
    private static boolean awaitMessage(ControlSocket socket, ControlCodec codec,
            java.util.function.Predicate<ControlDecode.Decoded> wanted) throws IOException {
        byte[] buf = new byte[ControlProtocol.MAX_DATAGRAM_BYTES];
        long deadline = System.nanoTime() + 10_000_000_000L;
        while (System.nanoTime() < deadline) {
            Optional<ControlSocket.Received> r = socket.receive(buf, 200);
            if (r.isPresent() && codec.decode(buf, 0, r.get().length())
                    instanceof ControlDecode.Decoded d && wanted.test(d)) {
                return true;
            }
        }
        return false;
    }

    private static DatagramSocket beaconListener(int port) throws IOException {
        DatagramSocket s = new DatagramSocket(null);
        s.setReuseAddress(true);
        s.bind(new InetSocketAddress(port));
        s.setSoTimeout(200);
        return s;
    }

    private Thread readBeacons(DatagramSocket s) {
        Thread t = new Thread(() -> {
            byte[] buf = new byte[2048];
            while (!Thread.currentThread().isInterrupted() && !s.isClosed()) {
                DatagramPacket p = new DatagramPacket(buf, buf.length);
                try {
                    s.receive(p);
                    beacons.add(java.util.Arrays.copyOf(p.getData(), p.getLength()));
                } catch (SocketTimeoutException e) {
                    // poll again
                } catch (IOException e) {
                    return;
                }
            }
        }, "beacon-listener");
        t.setDaemon(true);
        t.start();
        return t;
    }

    /** The link events of events.jsonl, in order (read while the jar writes it). */
    private static List<String> linkEvents(Path logs) {
        List<String> found = new ArrayList<>();
        for (String l : lines(logs.resolve("events.jsonl"))) {
            for (String e : List.of("link_up", "link_lost")) {
                if (l.contains("\"event\":\"" + e + "\"")) {
                    found.add(e);
                }
            }
        }
        return found;
    }

    private static String out(Path dir) {
        try {
            return Files.readString(dir.resolve("jar.out"), StandardCharsets.UTF_8);
        } catch (IOException e) {
            return "";
        }
    }

    private static List<String> lines(Path file) {
        try {
            return Files.readAllLines(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            return List.of();
        }
    }
}
