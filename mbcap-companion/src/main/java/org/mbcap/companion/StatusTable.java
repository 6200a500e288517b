package org.mbcap.companion;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.List;
import java.util.Locale;
import org.mbcap.control.ProtocolView;
import org.mbcap.control.StatusReport;
import org.mbcap.geo.UtmPoint;
import org.mbcap.protocol.ProtocolActivity;

/** Prints the fleet's status as a table for the pilot, or as JSON for scripts. */
final class StatusTable {

    private static final String STATUS_FORMAT = "%-6s %-11s %-26s %-10s %-26s %6s %5s %5s %6s%n";
    private static final String DISCOVER_FORMAT = "%-6s %-16s %-11s %-8s %-12s %6s %6s%n";

    private StatusTable() {
    }

    /** Returns the status table at {@code now} [System.nanoTime]. */
    static String status(List<FleetView.Row> rows, long now) {
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, STATUS_FORMAT, "ID", "STATE", "PROTOCOL", "MODE",
                "POSITION x,y,z [m]", "SPEED", "BATT", "PEERS", "AGE"));
        for (FleetView.Row r : rows) {
            StatusReport s = r.status();
            b.append(String.format(Locale.ROOT, STATUS_FORMAT, r.id(), s.state().label(),
                    protocol(s), s.mode().name() + (s.armed() ? "" : " (dis)"), position(s),
                    String.format(Locale.ROOT, "%.1f", s.speed()),
                    s.battery().isPresent() ? String.format(Locale.ROOT, "%.0f%%",
                            100 * s.battery().getAsDouble()) : "-",
                    s.peersHeard(), age(r, now)));
        }
        return b.toString();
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
        if (s.position().isPresent()) {
            UtmPoint p = s.position().get();
            o.putArray("position").add(p.x()).add(p.y()).add(p.z());
        } else {
            o.putNull("position");
        }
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

    private static String protocol(StatusReport s) {
        if (s.protocol().isEmpty()) {
            return "none";
        }
        ProtocolView p = s.protocol().get();
        String text = p.state().label() + (p.idAvoiding() >= 0 ? " <-> " + p.idAvoiding() : "");
        if (p.activity() == ProtocolActivity.PAUSED) {
            return text + " [HOLD]";
        }
        if (p.activity() == ProtocolActivity.STOPPED) {
            return "STOPPED (" + p.state().label() + ")";
        }
        return text;
    }

    private static String position(StatusReport s) {
        return s.position().map(p -> String.format(Locale.ROOT, "%.1f,%.1f,%.1f", p.x(), p.y(),
                p.z())).orElse("-");
    }

    /** The age, then what the pilot must know: silent (STALE), logs failing (LOGS!). */
    private static String age(FleetView.Row r, long now) {
        String a = String.format(Locale.ROOT, "%.1fs", r.ageSeconds(now));
        a = r.stale(now) ? a + " STALE" : a;
        return r.status().logFailing() ? a + " LOGS!" : a;
    }
}
