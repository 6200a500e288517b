package org.mbcap.companion;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import org.mbcap.control.ProtocolView;
import org.mbcap.control.StatusReport;
import org.mbcap.geo.GeoPoint;
import org.mbcap.protocol.ProtocolActivity;

/**
 * Prints the fleet's status as a table for the pilot, or as JSON for scripts. The table fits an
 * 80-column terminal: positions are latitude and longitude (degrees, 5 decimals, about 1 m),
 * altitude in metres above the run's reference; a mode in lower case means disarmed; STALE
 * replaces the state of a UAV silent for 3 s.
 */
final class StatusTable {

    /** Widths: ID 3, STATE 8, PROTOCOL 16, MODE 9, LAT 9, LON 10, ALT 4, SPD 4, BATT 4, AGE. */
    private static final String STATUS_FORMAT =
            "%-3s %-8s %-16s %-9s %9s %10s %4s %4s %4s %4s%n";
    private static final String DISCOVER_FORMAT = "%-6s %-16s %-11s %-8s %-12s %6s %6s%n";

    private StatusTable() {
    }

    /** Returns the status table at {@code now} [System.nanoTime]. */
    static String status(List<FleetView.Row> rows, long now) {
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, STATUS_FORMAT, "ID", "STATE", "PROTOCOL", "MODE",
                "LAT", "LON", "ALT", "SPD", "BATT", "AGE"));
        for (FleetView.Row r : rows) {
            StatusReport s = r.status();
            String mode = s.mode().name();
            Optional<GeoPoint> at = s.geoPosition();
            b.append(String.format(Locale.ROOT, STATUS_FORMAT, r.id(),
                    r.stale(now) ? "STALE" : state(s), protocol(s),
                    s.armed() ? mode : mode.toLowerCase(Locale.ROOT),
                    at.map(g -> String.format(Locale.ROOT, "%.5f", g.latitudeDeg()))
                            .orElse(s.position().isPresent() ? "no zone" : "-"),
                    at.map(g -> String.format(Locale.ROOT, "%.5f", g.longitudeDeg()))
                            .orElse("-"),
                    s.position().map(p -> String.format(Locale.ROOT, "%.0f", p.z())).orElse("-"),
                    String.format(Locale.ROOT, "%.1f", s.speed()),
                    s.battery().isPresent() ? String.format(Locale.ROOT, "%.0f%%",
                            100 * s.battery().getAsDouble()) : "-",
                    age(r, now)));
        }
        return b.toString();
    }

    /** The node state, in at most 8 characters. */
    private static String state(StatusReport s) {
        return switch (s.state()) {
            case CONFIGURING -> "setup";
            case LINK_LOST -> "no link";
            default -> s.state().label();
        };
    }

    /** Returns the discover table. */
    static String discover(List<FleetView.Row> rows, long now) {
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, DISCOVER_FORMAT, "ID", "ADDRESS", "STATE",
                "PROTOCOL", "SOFTWARE", "DROPS", "AGE"));
        for (FleetView.Row r : rows) {
            StatusReport s = r.status();
            b.append(String.format(Locale.ROOT, DISCOVER_FORMAT, r.id(),
                    r.from().getHostAddress(), s.state().label(), s.protocolName(),
                    s.software(), s.dropped(), age(r, now)));
        }
        return b.toString();
    }

    /** Returns the rows as a JSON array. */
    static ArrayNode json(List<FleetView.Row> rows, long now) {
        ArrayNode a = Json.array();
        for (FleetView.Row r : rows) {
            a.add(json(r, now));
        }
        return a;
    }

    private static ObjectNode json(FleetView.Row r, long now) {
        StatusReport s = r.status();
        ObjectNode o = Json.object();
        o.put("id", r.id());
        o.put("address", r.from().getHostAddress());
        o.put("state", s.state().name());
        if (s.protocol().isPresent()) {
            ProtocolView p = s.protocol().get();
            o.put("protocolState", p.state().name());
            o.put("protocolActivity", p.activity().name());
            o.put("idAvoiding", p.idAvoiding());
            o.put("event", p.event());
        } else {
            o.putNull("protocolState");
        }
        o.put("protocol", s.protocolName());
        o.put("mode", s.mode().name());
        o.put("armed", s.armed());
        Json.position(o, s.position(), s.plane());
        o.put("speed", s.speed());
        if (s.battery().isPresent()) {
            o.put("battery", s.battery().getAsDouble());
        } else {
            o.putNull("battery");
        }
        o.put("peers", s.peersHeard());
        o.put("missionSeq", s.missionSeq());
        o.put("dropped", s.dropped());
        o.put("software", s.software());
        o.put("ageSeconds", Math.round(r.ageSeconds(now) * 10) / 10.0);
        o.put("stale", r.stale(now));
        o.put("logFailing", s.logFailing());
        return o;
    }

    /**
     * The protocol state and the UAV it is avoiding ("Go on please>3"), "HOLD" first while
     * paused, "STOPPED" once stopped; 16 characters at most for one- and two-digit ids.
     */
    private static String protocol(StatusReport s) {
        if (s.protocol().isEmpty()) {
            return "none";
        }
        ProtocolView p = s.protocol().get();
        if (p.activity() == ProtocolActivity.STOPPED) {
            return "STOPPED";
        }
        String text = p.state().label().replace(",", "")
                + (p.idAvoiding() >= 0 ? ">" + p.idAvoiding() : "");
        return p.activity() == ProtocolActivity.PAUSED ? "HOLD " + text : text;
    }

    /** Seconds since the status, "%.1f" below 10 s; LOGS! when its logs fail (issue 23). */
    private static String age(FleetView.Row r, long now) {
        double a = r.ageSeconds(now);
        String text = String.format(Locale.ROOT, a < 9.95 ? "%.1f" : "%.0f", a);
        return r.status().logFailing() ? text + " LOGS!" : text;
    }
}
