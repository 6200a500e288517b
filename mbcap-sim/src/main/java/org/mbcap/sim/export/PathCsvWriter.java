package org.mbcap.sim.export;

import java.io.IOException;
import java.io.Writer;
import java.nio.file.Path;
import java.util.List;
import org.mbcap.geo.UtmPoint;
import org.mbcap.log.AtomicFiles;

/**
 * Writes one UAV's flown path as the reference's {@code <base>_<id>_path_test.csv} (§8).
 *
 * <p>Columns {@code x(m),y(m),z(m),zRelative(m),heading(rad),t(s),s(m/s),a(m/s²),Δd(m),d(m)}:
 * UTM x, y with 3 decimals; z absolute (reference altitude + the track's relative z) and
 * zRelative, 3 decimals; heading in radians, not rounded; t with 9 decimals; ground speed s, 3
 * decimals; a, the <em>unfiltered</em> Δspeed/Δt between consecutive samples, 3 decimals; Δd,
 * the horizontal step, and d, the cumulative horizontal distance, 3 decimals.
 *
 * <p>As in the reference: a row is written only when x or y changed (then Δd is the step) or,
 * failing that, z changed (then Δd is written as the literal {@code 0.0}); the first row is the
 * first sample dated t = 0, followed by the same sample at its real time if that is not 0.
 */
public final class PathCsvWriter {

    /** The header line, in the reference's column order and units. */
    public static final String HEADER =
            "x(m),y(m),z(m),zRelative(m),heading(rad),t(s),s(m/s),a(m/s²),Δd(m),d(m)";

    private PathCsvWriter() {
    }

    /** Writes the CSV of {@code track} to {@code file}, replacing it. */
    public static void write(UavTrack track, double referenceAltitude, Path file)
            throws IOException {
        AtomicFiles.writeText(file, out -> {
            write(track, referenceAltitude, out);
        });
    }

    /**
     * Writes the CSV of {@code track} to {@code out}, which is left open.
     *
     * @param referenceAltitude the run's reference altitude [m], added to z for the z column
     */
    public static void write(UavTrack track, double referenceAltitude, Writer out)
            throws IOException {
        out.write(HEADER);
        out.write('\n');
        List<TrackPoint> flown = track.flown();
        if (flown.isEmpty()) {
            return;
        }
        TrackPoint first = flown.get(0);
        row(out, first, 0.0, referenceAltitude, 0.0, "0.000", 0.0);
        if (first.t() != 0.0) {
            row(out, first, first.t(), referenceAltitude, 0.0, "0.000", 0.0);
        }
        UtmPoint last = first.position();
        double distance = 0;
        for (int i = 1; i < flown.size(); i++) {
            TrackPoint sample = flown.get(i);
            double acceleration = acceleration(flown.get(i - 1), sample);
            UtmPoint p = sample.position();
            if (p.x() != last.x() || p.y() != last.y()) {
                double step = last.distance2d(p);
                distance += step;
                row(out, sample, sample.t(), referenceAltitude, acceleration,
                        Decimals.fixed(step, 3), distance);
                last = p;
            } else if (p.z() != last.z()) {
                row(out, sample, sample.t(), referenceAltitude, acceleration, "0.0", distance);
                last = p;
            }
        }
    }

    /** Returns Δspeed/Δt between two raw samples, or 0 when they share a time stamp. */
    private static double acceleration(TrackPoint before, TrackPoint after) {
        double dt = after.t() - before.t();
        return dt > 0 ? (after.speed() - before.speed()) / dt : 0.0;
    }

    private static void row(Writer out, TrackPoint sample, double t, double referenceAltitude,
            double acceleration, String step, double distance) throws IOException {
        UtmPoint p = sample.position();
        out.write(Decimals.fixed(p.x(), 3) + ',' + Decimals.fixed(p.y(), 3) + ','
                + Decimals.fixed(p.z() + referenceAltitude, 3) + ',' + Decimals.fixed(p.z(), 3)
                + ',' + Double.toString(sample.heading()) + ',' + Decimals.fixed(t, 9) + ','
                + Decimals.fixed(sample.speed(), 3) + ',' + Decimals.fixed(acceleration, 3)
                + ',' + step + ',' + Decimals.fixed(distance, 3) + '\n');
    }
}
