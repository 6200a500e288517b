package org.mbcap.sim.export;

import java.util.List;
import java.util.Objects;
import org.mbcap.geo.UtmPoint;

/**
 * A point event of the run: where and when it happened and which UAVs took part.
 *
 * @param kind what happened
 * @param t when [s since the run start]
 * @param position where, in UTM
 * @param uavs the ids of the UAVs involved
 * @param note free text for tooltips and descriptions; empty if none
 */
public record Marker(MarkerKind kind, double t, UtmPoint position, List<Long> uavs,
        String note) {

    /** Copies the ids and checks the time. */
    public Marker {
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(position, "position");
        Objects.requireNonNull(note, "note");
        if (!Double.isFinite(t)) {
            throw new IllegalArgumentException("marker time must be finite: " + t);
        }
        uavs = List.copyOf(uavs);
    }

    /** Returns a one-line description: kind, time and UAVs, then the note if any. */
    public String describe() {
        StringBuilder s = new StringBuilder(kind.label()).append(" at t = ")
                .append(Decimals.fixed(t, 2)).append(" s");
        if (!uavs.isEmpty()) {
            s.append(uavs.size() == 1 ? ", UAV " : ", UAVs ");
            for (int i = 0; i < uavs.size(); i++) {
                s.append(i == 0 ? "" : ", ").append(uavs.get(i));
            }
        }
        if (!note.isEmpty()) {
            s.append(": ").append(note);
        }
        return s.toString();
    }
}
