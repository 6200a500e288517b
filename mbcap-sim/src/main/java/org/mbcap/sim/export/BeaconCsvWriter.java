package org.mbcap.sim.export;

import java.io.IOException;
import java.io.Writer;
import java.nio.file.Path;
import java.util.List;
import org.mbcap.geo.UtmPoint;
import org.mbcap.log.AtomicFiles;

/**
 * Writes one UAV's built beacons as the reference's {@code <base>_<id>_beacons.csv} (§8): the
 * capture time (9 decimals), then x, y of every point (UTM, 3 decimals).
 *
 * <p>The header is {@code time(s),x1,y1,x2,y2,...,xn,yn} with n the largest point count of any
 * beacon. Differs from ArduSim: its header reads {@code time(s),x1,y2,x2,y2,...} (sic), a typo
 * for y1; this one is the correct header. Rows of beacons with fewer points are padded with
 * empty fields, so every row has as many fields as the header (RFC 4180 §2.4).
 */
public final class BeaconCsvWriter {

    private BeaconCsvWriter() {
    }

    /** Writes the CSV to {@code file}, replacing it. */
    public static void write(List<BuiltBeacon> beacons, Path file) throws IOException {
        AtomicFiles.writeText(file, out -> {
            write(beacons, out);
        });
    }

    /**
     * Writes the CSV to {@code out}, one row per beacon in list order.
     *
     * @param beacons beacons of a single UAV
     */
    public static void write(List<BuiltBeacon> beacons, Writer out) throws IOException {
        int points = 0;
        for (BuiltBeacon b : beacons) {
            if (b.uavId() != beacons.get(0).uavId()) {
                throw new IllegalArgumentException("beacons of UAVs " + beacons.get(0).uavId()
                        + " and " + b.uavId() + " in one file");
            }
            points = Math.max(points, b.points().size());
        }
        StringBuilder header = new StringBuilder("time(s)");
        for (int i = 1; i <= points; i++) {
            header.append(",x").append(i).append(",y").append(i);
        }
        out.write(header.append('\n').toString());
        for (BuiltBeacon b : beacons) {
            StringBuilder row = new StringBuilder(Decimals.fixed(b.t(), 9));
            for (UtmPoint p : b.points()) {
                row.append(',').append(Decimals.fixed(p.x(), 3))
                        .append(',').append(Decimals.fixed(p.y(), 3));
            }
            for (int i = b.points().size(); i < points; i++) {
                row.append(",,");
            }
            out.write(row.append('\n').toString());
        }
    }
}
