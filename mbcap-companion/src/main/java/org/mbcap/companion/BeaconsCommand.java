package org.mbcap.companion;

import java.io.IOException;
import java.io.PrintWriter;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetSocketAddress;
import java.net.SocketTimeoutException;
import java.util.EnumMap;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.Callable;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.DecodeResult;
import org.mbcap.beacon.PointEncoding;
import org.mbcap.beacon.RejectReason;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.net.UdpBroadcastRadio;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code beacons}: decodes the MBCAP beacons on the air live, one line each, like the
 * reference's protocol dialog (reference §10). Beacons are not signed (paper Fig. 3), so no key
 * is needed; the point encoding (MBCAP-e float64 or MBCAP-i float32) is told by the length.
 */
@Command(name = "beacons", mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = {"Listens on the beacon port and prints every MBCAP beacon heard: "
                + "sender, protocol state, the UAV it avoids, event, speeds, position, "
                + "predicted points.", "Runs until Ctrl-C or --for; undecodable datagrams are "
                + "counted and summarised at the end."})
final class BeaconsCommand implements Callable<Integer> {

    private static final Pattern ZONE = Pattern.compile("(\\d{1,2})\\s*([NnSs])");

    @Spec
    private CommandSpec spec;

    @Option(names = "--port", paramLabel = "PORT", description = "The beacon UDP port "
            + "(default: ${DEFAULT-VALUE}, reference §2.3).",
            defaultValue = "" + UdpBroadcastRadio.DEFAULT_PORT)
    private int port;

    @Option(names = "--for", paramLabel = "SECONDS", description = "Stop after this long "
            + "(default: until Ctrl-C).")
    private Double duration;

    @Option(names = "--id", paramLabel = "N", description = "Only beacons from UAV N.")
    private Long only;

    @Option(names = "--json", description = "Print one JSON object a beacon.")
    private boolean json;

    @Option(names = "--zone", paramLabel = "ZONE", description = "The fleet's UTM zone, as "
            + "mbcap-sim and mbcap-uav print it (e.g. 30N, 55S): positions are then shown as "
            + "latitude and longitude. Beacons carry UTM metres without their zone (paper "
            + "Fig. 3).")
    private String zone;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        if (port < 1 || port > 65535) {
            err.println("mbcap-companion: --port must be 1-65535, was " + port);
            return ExitCodes.USAGE;
        }
        Optional<String> invalid = duration == null ? Optional.empty()
                : Seconds.check("--for", duration, Seconds.WEEK);
        if (invalid.isEmpty() && only != null && only <= 0) {
            invalid = Optional.of("--id " + only + ": UAV ids are positive");
        }
        if (invalid.isPresent()) {
            err.println("mbcap-companion: " + invalid.get());
            return ExitCodes.USAGE;
        }
        Optional<UtmProjection> plane;
        try {
            plane = zone == null ? Optional.empty() : Optional.of(parseZone(zone));
        } catch (IllegalArgumentException e) {
            err.println("mbcap-companion: --zone " + e.getMessage());
            return ExitCodes.USAGE;
        }
        BeaconCodec wide = new BeaconCodec(PointEncoding.DOUBLE);
        BeaconCodec narrow = new BeaconCodec(PointEncoding.FLOAT);
        Map<RejectReason, Long> bad = new EnumMap<>(RejectReason.class);
        long heard = 0;
        try (DatagramSocket socket = new DatagramSocket(null)) {
            socket.setReuseAddress(true);
            socket.bind(new InetSocketAddress(port));
            if (!json) {
                out.println("Listening for MBCAP beacons on UDP port " + port + " (Ctrl-C to "
                        + "quit)" + (plane.isPresent() ? "" : "; positions are UTM metres, zone"
                        + " unknown: --zone 30N shows latitude and longitude"));
                out.flush();
            }
            byte[] buf = new byte[BeaconCodec.MAX_DATAGRAM_BYTES + 1];
            long end = duration == null ? Long.MAX_VALUE
                    : System.nanoTime() + Math.round(duration * 1e9);
            while (!Thread.currentThread().isInterrupted()) {
                long left = (end - System.nanoTime()) / 1_000_000L;
                if (left <= 0) {
                    break;
                }
                socket.setSoTimeout((int) Math.min(left, 500));
                DatagramPacket p = new DatagramPacket(buf, buf.length);
                try {
                    socket.receive(p);
                } catch (SocketTimeoutException e) {
                    continue;
                }
                DecodeResult r = wide.decode(buf, 0, p.getLength());
                String preset = "MBCAP-e";
                if (r instanceof DecodeResult.Rejected rej
                        && rej.reason() == RejectReason.LENGTH_MISMATCH) {
                    DecodeResult n = narrow.decode(buf, 0, p.getLength());
                    if (n instanceof DecodeResult.Decoded) {
                        r = n;
                        preset = "MBCAP-i";
                    }
                }
                if (r instanceof DecodeResult.Rejected rej) {
                    bad.merge(rej.reason(), 1L, Long::sum);
                    continue;
                }
                Beacon b = ((DecodeResult.Decoded) r).beacon();
                if (only != null && b.senderId() != only) {
                    continue;
                }
                heard++;
                out.println(json ? json(b, preset, p, plane) : line(b, preset, plane));
                out.flush();
            }
        } catch (IOException e) {
            err.println("mbcap-companion: cannot listen on UDP port " + port + ": "
                    + e.getMessage());
            return ExitCodes.UNAVAILABLE;
        }
        if (!bad.isEmpty()) {
            err.println("mbcap-companion: " + bad.values().stream().mapToLong(Long::longValue)
                    .sum() + " datagram(s) on port " + port + " were not beacons: " + bad);
        }
        if (!json) {
            out.println(heard + " beacon(s) heard.");
        }
        out.flush();
        return heard > 0 ? ExitCodes.OK : ExitCodes.NO_ANSWER;
    }

    /** Reads a UTM zone as people write it: 1-60 and N or S ("30N", "55S"). */
    static UtmProjection parseZone(String text) {
        Matcher m = ZONE.matcher(text.trim());
        int number = m.matches() ? Integer.parseInt(m.group(1)) : 0;
        if (number < 1 || number > 60) {
            throw new IllegalArgumentException("must be a UTM zone 1-60 and N or S, such as 30N,"
                    + " was " + text);
        }
        return UtmProjection.of(number, m.group(2).equalsIgnoreCase("N"));
    }

    private static String line(Beacon b, String preset, Optional<UtmProjection> plane) {
        UtmPoint p = b.points().isEmpty() ? new UtmPoint(0, 0, 0) : b.position();
        String at = plane.map(z -> {
            GeoPoint g = z.toGeo(p);
            return String.format(Locale.ROOT, "%.6f,%.6f %.1f m", g.latitudeDeg(),
                    g.longitudeDeg(), p.z());
        }).orElse(String.format(Locale.ROOT, "UTM %.1f E %.1f N %.1f m", p.x(), p.y(), p.z()));
        return String.format(Locale.ROOT, "%s UAV %d %-14s avoiding %-4s event %d%s  speed "
                + "%.1f/%.1f m/s  at %s  %d points  age %.0f ms  (%s)",
                java.time.LocalTime.now().withNano(0), b.senderId(), b.state().label(),
                b.idAvoiding() == Beacon.NO_UAV ? "-" : String.valueOf(b.idAvoiding()), b.event(),
                b.landing() ? " LANDING" : "", b.speed(), b.plannedSpeed(), at,
                b.points().size(), b.ageNanos() / 1e6, preset);
    }

    private static String json(Beacon b, String preset, DatagramPacket from,
            Optional<UtmProjection> plane) {
        UtmPoint p = b.points().isEmpty() ? new UtmPoint(0, 0, 0) : b.position();
        var o = Json.object();
        o.put("time", System.currentTimeMillis());
        o.put("from", from.getAddress().getHostAddress());
        o.put("id", b.senderId());
        o.put("preset", preset);
        o.put("state", b.state().name());
        o.put("idAvoiding", b.idAvoiding());
        o.put("event", b.event());
        o.put("landing", b.landing());
        o.put("speed", b.speed());
        o.put("plannedSpeed", b.plannedSpeed());
        Json.position(o, Optional.of(p), plane);
        o.put("points", b.points().size());
        o.put("ageMillis", b.ageNanos() / 1e6);
        return o.toString();
    }
}
