package org.mbcap.sim.export;

import java.io.IOException;
import java.io.Writer;
import java.nio.file.Path;
import java.util.List;
import org.mbcap.geo.UtmPoint;
import org.mbcap.log.AtomicFiles;

/**
 * Writes one UAV's movement as an NS-2 mobility script, which NS-3's {@code Ns2MobilityHelper}
 * also reads: the reference's {@code <base>_<id>_mobility_NS2.txt} and {@code _3D.txt} (§8).
 *
 * <p>The node is always {@code $node_(0)}, as in the reference: one file per UAV. The file opens
 * with {@code $node_(0) set X_ <x>} and {@code set Y_ <y>} (and {@code Z_} in 3-D), then lists
 * {@code $ns_ at <t> $node_(0) set X_ <x>} and the same for Y_ (and Z_) for every move, and
 * ends with an entry at {@code endTime} repeating the last position. Coordinates are absolute
 * UTM metres with 2 decimals, times seconds since the run start.
 */
public final class Ns2MobilityWriter {

    private Ns2MobilityWriter() {
    }

    /** Writes the 2-D script of {@code track} to {@code file}; see {@link #write2d}. */
    public static void write2d(UavTrack track, double endTime, Path file) throws IOException {
        AtomicFiles.writeText(file, out -> {
            write2d(track, endTime, out);
        });
    }

    /**
     * Writes the 2-D script of {@code track}: only horizontal moves count.
     *
     * @param endTime the latest sample time of all UAVs [s] ({@link UavTrack#latestSampleTime})
     */
    public static void write2d(UavTrack track, double endTime, Writer out) throws IOException {
        write(MobilityTrace.of(track, false, endTime), false, 0, out);
    }

    /** Writes the 3-D script of {@code track} to {@code file}; see {@link #write3d}. */
    public static void write3d(UavTrack track, double endTime, double referenceAltitude,
            Path file) throws IOException {
        AtomicFiles.writeText(file, out -> {
            write3d(track, endTime, referenceAltitude, out);
        });
    }

    /**
     * Writes the 3-D script of {@code track}: vertical-only moves count too, and Z_ is the
     * absolute altitude, reference altitude plus the track's relative z, as the reference's z.
     *
     * @param endTime the latest sample time of all UAVs [s] ({@link UavTrack#latestSampleTime})
     * @param referenceAltitude the run's reference altitude [m]
     */
    public static void write3d(UavTrack track, double endTime, double referenceAltitude,
            Writer out) throws IOException {
        write(MobilityTrace.of(track, true, endTime), true, referenceAltitude, out);
    }

    private static void write(List<MobilityTrace.Entry> entries, boolean vertical,
            double referenceAltitude, Writer out) throws IOException {
        for (int i = 0; i < entries.size(); i++) {
            MobilityTrace.Entry e = entries.get(i);
            String prefix = i == 0 ? "" : "$ns_ at " + Decimals.trimmed(e.t(), 9) + " ";
            UtmPoint p = e.position();
            out.write(prefix + "$node_(0) set X_ " + Decimals.fixed(p.x(), 2) + '\n');
            out.write(prefix + "$node_(0) set Y_ " + Decimals.fixed(p.y(), 2) + '\n');
            if (vertical) {
                out.write(prefix + "$node_(0) set Z_ "
                        + Decimals.fixed(p.z() + referenceAltitude, 2) + '\n');
            }
        }
    }
}
