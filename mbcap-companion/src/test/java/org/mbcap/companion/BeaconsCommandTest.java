package org.mbcap.companion;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.PointEncoding;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.net.UdpBroadcastRadio;

/**
 * {@code beacons} decodes real MBCAP-e and MBCAP-i beacons broadcast on loopback UDP, and
 * counts a datagram that is not a beacon without stopping.
 */
class BeaconsCommandTest {

    @Test
    void decodesBothPresetsLiveAndCountsJunk() throws Exception {
        int port;
        try (DatagramSocket s = new DatagramSocket(0)) {
            port = s.getLocalPort();
        }
        Beacon wide = new Beacon(7, 3, ProtocolState.STAND_STILL, false, 9, 10f, 2.5f,
                1_000_000, List.of(new UtmPoint(728200.5, 4373694.25, 10),
                        new UtmPoint(728201, 4373694, 10)));
        Beacon narrow = new Beacon(9, 3, ProtocolState.OVERTAKING, false, 7, 10f, 9f,
                2_000_000, List.of(new UtmPoint(728300, 4373694, 10)));
        byte[] e = new BeaconCodec(PointEncoding.DOUBLE).encode(wide);
        byte[] i = new BeaconCodec(PointEncoding.FLOAT).encode(narrow);
        CompletableFuture<Cli.Result> listening = CompletableFuture.supplyAsync(() ->
                Cli.run("beacons", "--port", String.valueOf(port), "--for", "2.5", "--json",
                        "--zone", "30N"));
        CompletableFuture<Cli.Result> text = CompletableFuture.supplyAsync(() ->
                Cli.run("beacons", "--port", String.valueOf(port), "--for", "2.5", "--id", "9"));
        awaitBound(port, 2);  // datagrams sent before a listener binds are lost to it
        try (UdpBroadcastRadio radio = UdpBroadcastRadio.open(InetAddress.getByName(
                "127.255.255.255"), port)) {
            radio.broadcast(e, 0, e.length);
            radio.broadcast(new byte[] {1, 2, 3}, 0, 3);
            radio.broadcast(i, 0, i.length);
        }
        Cli.Result r = listening.get(10, TimeUnit.SECONDS);
        assertThat(r.code()).as(r.toString()).isZero();
        List<JsonNode> lines = r.jsonLines();
        assertThat(lines).hasSize(2);
        assertThat(lines.get(0).get("id").asLong()).isEqualTo(7);
        assertThat(lines.get(0).get("preset").asText()).isEqualTo("MBCAP-e");
        assertThat(lines.get(0).get("state").asText()).isEqualTo("STAND_STILL");
        assertThat(lines.get(0).get("idAvoiding").asLong()).isEqualTo(9);
        // UTM beside its zone, and the latitude and longitude a person reads (Valencia).
        JsonNode utm = lines.get(0).get("utm");
        assertThat(utm.get("zone").asText()).isEqualTo("30N");
        assertThat(utm.get("easting").asDouble()).isEqualTo(728200.5);
        GeoPoint at = UtmProjection.of(30, true).toGeo(new UtmPoint(728200.5, 4373694.25, 0));
        assertThat(lines.get(0).get("position").get("lat").asDouble())
                .isEqualTo(at.latitudeDeg());
        assertThat(lines.get(0).get("position").get("lon").asDouble())
                .isEqualTo(at.longitudeDeg()).isBetween(-0.35, -0.34);
        assertThat(lines.get(0).get("position").get("alt").asDouble()).isEqualTo(10);
        assertThat(lines.get(0).get("points").asInt()).isEqualTo(2);
        assertThat(lines.get(1).get("id").asLong()).isEqualTo(9);
        assertThat(lines.get(1).get("preset").asText()).isEqualTo("MBCAP-i");
        assertThat(r.err()).contains("1 datagram(s)").contains("TOO_SHORT");

        Cli.Result t = text.get(10, TimeUnit.SECONDS);
        assertThat(t.out()).contains("UAV 9 Overtaking").contains("avoiding 7")
                .contains("(MBCAP-i)").doesNotContain("UAV 7 ").contains("1 beacon(s) heard.")
                .contains("zone unknown: --zone 30N shows latitude and longitude")
                .contains("at UTM 728300.0 E 4373694.0 N 10.0 m");

        Cli.Result none = Cli.run("beacons", "--port", String.valueOf(port), "--for", "0.3");
        assertThat(none.code()).isEqualTo(ExitCodes.NO_ANSWER);
        Cli.Result badZone = Cli.run("beacons", "--port", String.valueOf(port), "--zone", "61X");
        assertThat(badZone.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(badZone.err()).contains("--zone must be a UTM zone 1-60 and N or S");
    }

    /**
     * Waits up to 20 s until {@code n} UDP sockets are bound to {@code port}, as the kernel's
     * socket table says: the listeners start cold (Picocli, Jackson) and a fixed sleep lost
     * the race on a loaded host.
     */
    private static void awaitBound(int port, int n) throws IOException, InterruptedException {
        String suffix = String.format(Locale.ROOT, ":%04X", port);
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
        long bound = 0;
        while (System.nanoTime() < end) {
            bound = 0;
            for (String table : List.of("/proc/net/udp", "/proc/net/udp6")) {
                Path p = Path.of(table);
                if (Files.exists(p)) {
                    bound += Files.readAllLines(p).stream().skip(1)
                            .map(l -> l.trim().split("\\s+")[1])
                            .filter(local -> local.endsWith(suffix)).count();
                }
            }
            if (bound >= n) {
                return;
            }
            Thread.sleep(20);
        }
        throw new AssertionError(bound + " of " + n + " listeners bound to port " + port);
    }
}
