package org.mbcap.sim.export;

import java.io.IOException;
import java.io.Writer;
import java.nio.file.Path;
import java.util.List;
import org.mbcap.geo.UtmPoint;
import org.mbcap.log.AtomicFiles;

/**
 * Writes the movement of all UAVs in the BonnMotion format that OMNeT++ INET's {@code
 * BonnMotionMobility} reads: the reference's {@code <base>_mobility_OMNeT-INET-BoonMotionModel.txt}
 * and its {@code _3D} variant (§8; the reference's file names misspell "Bonn").
 *
 * <p>One line per UAV, in list order: space-separated waypoints "t x y" (2-D) or "t x y z"
 * (3-D), the first at t = 0, with the position rules of the NS-2 files ({@link
 * Ns2MobilityWriter}) and a final entry at the latest sample time of all UAVs. Coordinates are
 * absolute UTM metres with 2 decimals.
 */
public final class BonnMotionWriter {

    private BonnMotionWriter() {
    }

    /** Writes the 2-D file for {@code tracks} to {@code file}. */
    public static void write2d(List<UavTrack> tracks, Path file) throws IOException {
        AtomicFiles.writeText(file, out -> {
            write2d(tracks, out);
        });
    }

    /** Writes the 2-D lines for {@code tracks}: only horizontal moves count. */
    public static void write2d(List<UavTrack> tracks, Writer out) throws IOException {
        write(tracks, false, 0, out);
    }

    /** Writes the 3-D file for {@code tracks} to {@code file}. */
    public static void write3d(List<UavTrack> tracks, double referenceAltitude, Path file)
            throws IOException {
        AtomicFiles.writeText(file, out -> {
            write3d(tracks, referenceAltitude, out);
        });
    }

    /**
     * Writes the 3-D lines for {@code tracks}: vertical-only moves count too, and z is the
     * absolute altitude, {@code referenceAltitude} plus the track's relative z.
     */
    public static void write3d(List<UavTrack> tracks, double referenceAltitude, Writer out)
            throws IOException {
        write(tracks, true, referenceAltitude, out);
    }

    private static void write(List<UavTrack> tracks, boolean vertical,
            double referenceAltitude, Writer out) throws IOException {
        double endTime = UavTrack.latestSampleTime(tracks);
        for (UavTrack track : tracks) {
            StringBuilder line = new StringBuilder();
            for (MobilityTrace.Entry e : MobilityTrace.of(track, vertical, endTime)) {
                UtmPoint p = e.position();
                if (line.length() > 0) {
                    line.append(' ');
                }
                line.append(Decimals.trimmed(e.t(), 9)).append(' ')
                        .append(Decimals.fixed(p.x(), 2)).append(' ')
                        .append(Decimals.fixed(p.y(), 2));
                if (vertical) {
                    line.append(' ').append(Decimals.fixed(p.z() + referenceAltitude, 2));
                }
            }
            out.write(line.append('\n').toString());
        }
    }
}
