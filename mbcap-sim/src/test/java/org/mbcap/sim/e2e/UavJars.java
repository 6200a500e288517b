package org.mbcap.sim.e2e;

import static org.assertj.core.api.Assertions.fail;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.net.DatagramSocket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import org.mbcap.geo.GeoPoint;
import org.mbcap.mission.QgcWplWriter;
import org.mbcap.sim.scenario.UavSpec;
import org.mbcap.sim.sitl.HomeLocation;

/**
 * What the attack tests (FloodSoak, FloodIT, ReplayAcrossRestartsIT) need to run deployment jars in
 * namespaces: the jar (by default this build's; {@code -Dmbcap.uav.jar=PATH} runs another, to
 * show an attack succeeding against an older build), reading their logs, small waits.
 */
final class UavJars {

    /** The jar under test. */
    static final String JAR_PROPERTY = "mbcap.uav.jar";
    private static final Path UAV_JAR = Path.of("..", "mbcap-uav", "target", "mbcap-uav.jar");
    private static final ObjectMapper JSON = new ObjectMapper();

    private UavJars() {
    }

    /** Returns the deployment jar to run, failing (never skipping) if it is not there. */
    static Path jar() {
        String other = System.getProperty(JAR_PROPERTY);
        Path jar = (other != null ? Path.of(other) : UAV_JAR).toAbsolutePath().normalize();
        if (!Files.isRegularFile(jar)) {
            fail("the deployment jar " + jar + " is missing: `./mvnw -B verify` packages "
                    + "mbcap-uav before mbcap-sim's tests; alone, build it with `./mvnw -B -o "
                    + "-pl mbcap-uav -am package -DskipTests`");
        }
        return jar;
    }

    /** Returns {@code java} of this JVM. */
    static String java() {
        return Path.of(System.getProperty("java.home"), "bin", "java").toString();
    }

    /** Returns a free UDP port of this host. */
    static int freeUdpPort() throws IOException {
        try (DatagramSocket s = new DatagramSocket(0)) {
            return s.getLocalPort();
        }
    }

    /** Returns the homes of {@code uavs}, for a SitlServer. */
    /**
     * Writes {@code spec}'s mission and uav.json into {@code uav} and returns the command line
     * of a jar flying them in a flood test: 64 MB of heap, a GC log, signed by {@code keyFile}.
     */
    static List<String> floodedJar(Path uav, UavSpec spec, String fc, String broadcast,
            String protocol, Path logFolder, Path keyFile, int controlPort) throws IOException {
        Path mission = uav.resolve("mission.waypoints");
        QgcWplWriter.write(spec.mission(), mission);
        Path config = uav.resolve("uav.json");
        Files.writeString(config, String.format(Locale.ROOT,
                "{\"plannedSpeed\": %.1f, \"startupTimeout\": 60}%n", spec.speed()));
        return List.of(java(), "-Xmx64m", "-Xlog:gc:file=" + uav.resolve("gc.log"), "-jar",
                jar().toString(), "--fc", fc, "--mission", mission.toString(),
                "--broadcast", broadcast, "--id", "auto", "--protocol", protocol,
                "--log", logFolder.toString(), "--fleet-key", keyFile.toString(),
                "--control-port", Integer.toString(controlPort), "--config", config.toString());
    }

    static List<HomeLocation> homes(List<UavSpec> uavs) {
        List<HomeLocation> homes = new ArrayList<>();
        for (UavSpec u : uavs) {
            GeoPoint h = u.mission().home().orElseThrow();
            homes.add(new HomeLocation(h.latitudeDeg(), h.longitudeDeg(), h.altitude(), 0));
        }
        return homes;
    }

    /** Waits up to {@code seconds} for {@code out} to say {@code text}, while {@code p} runs. */
    static void awaitOutput(Process p, Path out, String text, long seconds, String who)
            throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(seconds);
        while (!read(out).contains(text)) {
            if (!p.isAlive() || System.nanoTime() > deadline) {
                fail(who + " did not say '" + text + "'; it said:\n" + read(out));
            }
            Thread.sleep(100);
        }
    }

    /** Returns the events of a jar's {@code events.jsonl}. */
    static List<JsonNode> events(Path file) throws IOException {
        List<JsonNode> out = new ArrayList<>();
        for (String line : Files.readAllLines(file, StandardCharsets.UTF_8)) {
            out.add(JSON.readTree(line));
        }
        return out;
    }

    /** Returns the events named {@code name}. */
    static List<JsonNode> named(List<JsonNode> events, String name) {
        return events.stream().filter(e -> e.get("event").asText().equals(name)).toList();
    }

    /** Returns the text of {@code file}, empty if it cannot be read. */
    static String read(Path file) {
        try {
            return Files.readString(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            return "";
        }
    }

    /** Returns the CPU time a process has used so far [s], from /proc. */
    static double cpuSeconds(long pid) {
        try {
            String stat = Files.readString(Path.of("/proc", Long.toString(pid), "stat"));
            String[] f = stat.substring(stat.lastIndexOf(')') + 2).split(" ");
            // utime and stime are fields 14 and 15 of stat, 12 and 13 after the name
            return (Long.parseLong(f[11]) + Long.parseLong(f[12])) / 100.0;
        } catch (IOException | RuntimeException e) {
            return Double.NaN;
        }
    }
}
