package org.mbcap.mission;

import java.nio.file.Path;
import java.util.Locale;

/**
 * Reads a mission file with the reader its extension names: {@code .waypoints} and {@code .txt}
 * (QGC WPL 110, reference §9.1), {@code .plan} (QGroundControl JSON) and {@code .kml} (one
 * Google Earth path, reference §9.2).
 */
public final class MissionFiles {

    private MissionFiles() {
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
