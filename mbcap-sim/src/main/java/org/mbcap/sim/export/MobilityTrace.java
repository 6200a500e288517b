package org.mbcap.sim.export;

import java.util.ArrayList;
import java.util.List;
import org.mbcap.geo.UtmPoint;

/**
 * Picks the timed positions the reference's mobility files list (§8): the first sample at
 * t = 0, the same sample again at its real time if that is not 0, every later sample that
 * moved (horizontally, or in 3-D also vertically), and a final entry at the run's end time
 * repeating the last position.
 */
final class MobilityTrace {

    /** A position at a time [s since the run start]. */
    record Entry(double t, UtmPoint position) {
    }

    private MobilityTrace() {
    }

    /**
     * Returns the entries of {@code track}; empty if it has no sample.
     *
     * @param vertical whether a vertical-only move counts as a move (the 3-D files)
     * @param endTime the latest sample time of all UAVs [s]
     */
    static List<Entry> of(UavTrack track, boolean vertical, double endTime) {
        List<TrackPoint> flown = track.flown();
        List<Entry> entries = new ArrayList<>();
        if (flown.isEmpty()) {
            return entries;
        }
        TrackPoint first = flown.get(0);
        entries.add(new Entry(0.0, first.position()));
        if (first.t() != 0.0) {
            entries.add(new Entry(first.t(), first.position()));
        }
        TrackPoint last = first;
        for (int i = 1; i < flown.size(); i++) {
            TrackPoint sample = flown.get(i);
            UtmPoint p = sample.position();
            UtmPoint q = last.position();
            boolean moved = p.x() != q.x() || p.y() != q.y() || vertical && p.z() != q.z();
            if (moved) {
                entries.add(new Entry(sample.t(), p));
                last = sample;
            }
        }
        if (last.t() < endTime) {
            entries.add(new Entry(endTime, last.position()));
        }
        return entries;
    }
}
