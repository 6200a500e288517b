package org.mbcap.mission;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.zip.ZipEntry;
import java.util.zip.ZipException;
import java.util.zip.ZipInputStream;

/**
 * Reads a mission file with the reader its extension names: {@code .waypoints} and {@code .txt}
 * (QGC WPL 110, as QGroundControl and Mission Planner write it, reference §9.1), {@code .plan}
 * (QGroundControl JSON), {@code .kml} (one Google Earth or QGroundControl path, reference §9.2)
 * and {@code .kmz} (a zipped KML, as Google Earth saves it: its {@code doc.kml}, else its first
 * {@code .kml} entry).
 */
public final class MissionFiles {

    /**
     * The largest mission file read [bytes]: 65 535 items, what MAVLink can upload, take about
     * 7 MB as QGC WPL and 30 MB as a .plan; a larger file is refused before it is read (issue
     * 23: a huge or endless input must not exhaust the heap).
     */
    public static final long MAX_FILE_BYTES = 64L << 20;

    /** The largest KML a KMZ may unpack to: far above any mission, far below a zip bomb. */
    private static final int MAX_KML_BYTES = 64 << 20;

    private MissionFiles() {
    }

    /**
     * Checks that {@code file} is a regular file of at most {@code maxBytes}, when it exists
     * (a missing one is for its reader to report).
     *
     * @throws MissionFormatException naming the file, line 0, otherwise
     */
    static void checkSize(Path file, long maxBytes) throws MissionFormatException {
        try {
            if (!Files.exists(file) || Files.isDirectory(file)) {
                return;  // for its reader to report as it always did
            }
            if (!Files.isRegularFile(file)) {
                throw new MissionFormatException(file, 0, "not a regular file");
            }
            long size = Files.size(file);
            if (size > maxBytes) {
                throw new MissionFormatException(file, 0, size + " bytes, more than the "
                        + maxBytes + " a mission file may have");
            }
        } catch (IOException e) {
            throw MissionFormatException.cannotRead(file, e);
        }
    }

    /** Reads {@code file} with {@link MissionReadOptions#DEFAULTS}. */
    public static Mission read(Path file) throws MissionFormatException {
        return read(file, MissionReadOptions.DEFAULTS);
    }

    /** Reads {@code file}, turning a KML path into a mission with {@code kmlOptions}. */
    public static Mission read(Path file, KmlMissionOptions kmlOptions)
            throws MissionFormatException {
        return read(file, MissionReadOptions.DEFAULTS.withKml(kmlOptions));
    }

    /**
     * Reads {@code file} as {@code options} say.
     *
     * @throws MissionFormatException for an unknown extension, an unreadable file (line 0), or
     *     a file its reader rejects
     */
    public static Mission read(Path file, MissionReadOptions options)
            throws MissionFormatException {
        checkSize(file, MAX_FILE_BYTES);
        Path name = file.getFileName();
        String lower = name == null ? "" : name.toString().toLowerCase(Locale.ROOT);
        if (lower.endsWith(".waypoints") || lower.endsWith(".txt")) {
            return QgcWplReader.read(file, options.guidedTakeoff());
        }
        if (lower.endsWith(".plan")) {
            return QgcPlanReader.read(file, options.guidedTakeoff());
        }
        if (lower.endsWith(".kml")) {
            return new KmlMissionReader(options.kml()).readSingle(file);
        }
        if (lower.endsWith(".kmz")) {
            return readKmz(file, options.kml());
        }
        throw new MissionFormatException(file, 0, "unsupported mission file extension; expected"
                + " .waypoints or .txt (QGC WPL 110), .plan (QGroundControl), .kml or .kmz"
                + " (Google Earth, QGroundControl)");
    }

    private static Mission readKmz(Path file, KmlMissionOptions kml)
            throws MissionFormatException {
        String entry = null;
        byte[] text = null;
        try (ZipInputStream zip = new ZipInputStream(Files.newInputStream(file))) {
            for (ZipEntry e = zip.getNextEntry(); e != null; e = zip.getNextEntry()) {
                String lower = e.getName().toLowerCase(Locale.ROOT);
                boolean doc = lower.equals("doc.kml");
                if (!e.isDirectory() && lower.endsWith(".kml") && (text == null || doc)) {
                    entry = e.getName();
                    text = bounded(zip, file, entry);
                    if (doc) {
                        break;
                    }
                }
            }
        } catch (ZipException e) {
            throw new MissionFormatException(file, 0, "not a KMZ (zip) file: " + e.getMessage(),
                    e);
        } catch (IOException e) {
            throw MissionFormatException.cannotRead(file, e);
        }
        if (text == null) {
            throw new MissionFormatException(file, 0, "the KMZ holds no .kml file");
        }
        return new KmlMissionReader(kml).readSingle(file + "!/" + entry,
                new ByteArrayInputStream(text));
    }

    private static byte[] bounded(InputStream in, Path file, String entry)
            throws IOException, MissionFormatException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        byte[] buffer = new byte[8192];
        for (int n = in.read(buffer); n >= 0; n = in.read(buffer)) {
            out.write(buffer, 0, n);
            if (out.size() > MAX_KML_BYTES) {
                throw new MissionFormatException(file, 0, entry + " unpacks to more than "
                        + (MAX_KML_BYTES >> 20) + " MiB; no mission is that large");
            }
        }
        return out.toByteArray();
    }
}
