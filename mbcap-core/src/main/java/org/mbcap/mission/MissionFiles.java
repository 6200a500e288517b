package org.mbcap.mission;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

/**
 * Reads a mission file with the reader its extension names: {@code .waypoints} and {@code .txt}
 * (QGC WPL 110, reference §9.1), {@code .plan} (QGroundControl JSON) and {@code .kml} (one
 * Google Earth path, reference §9.2).
 */
public final class MissionFiles {

    /**
     * The largest mission file read [bytes]: 65 535 items, what MAVLink can upload, take about
     * 7 MB as QGC WPL and 30 MB as a .plan; a larger file is refused before it is read (issue
     * 23: a huge or endless input must not exhaust the heap).
     */
    public static final long MAX_FILE_BYTES = 64L << 20;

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

    /** Reads {@code file}; a KML path becomes a mission with {@link KmlMissionOptions#DEFAULTS}. */
    public static Mission read(Path file) throws MissionFormatException {
        return read(file, KmlMissionOptions.DEFAULTS);
    }

    /**
     * Reads {@code file}, turning a KML path into a mission with {@code kmlOptions}.
     *
     * @throws MissionFormatException for an unknown extension, an unreadable file (line 0), or
     *     a file its reader rejects
     */
    public static Mission read(Path file, KmlMissionOptions kmlOptions)
            throws MissionFormatException {
        checkSize(file, MAX_FILE_BYTES);
        Path name = file.getFileName();
        String lower = name == null ? "" : name.toString().toLowerCase(Locale.ROOT);
        if (lower.endsWith(".waypoints") || lower.endsWith(".txt")) {
            return QgcWplReader.read(file);
        }
        if (lower.endsWith(".plan")) {
            return QgcPlanReader.read(file);
        }
        if (lower.endsWith(".kml")) {
            return new KmlMissionReader(kmlOptions).readSingle(file);
        }
        throw new MissionFormatException(file, 0, "unsupported mission file extension; expected"
                + " .waypoints or .txt (QGC WPL 110), .plan (QGroundControl) or .kml (Google"
                + " Earth)");
    }
}
