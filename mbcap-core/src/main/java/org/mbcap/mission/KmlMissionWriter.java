package org.mbcap.mission;

import java.io.IOException;
import java.io.StringWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.mbcap.geo.GeoPoint;

/**
 * Writes missions as one Google Earth KML document: one Placemark "UAV i" (i from 0, the
 * mission's index) with one {@code <LineString>} per mission, altitudes relative to the ground.
 *
 * <p>KML keeps only the path: the position of every take-off and waypoint. LAND and RTL items,
 * the frames, the parameters and autocontinue are not written, so {@link KmlMissionReader}
 * gives them back as its {@link KmlMissionOptions} say (reference §9.2); with matching options a
 * mission made of a take-off, waypoints in frame GLOBAL_RELATIVE_ALT and an optional end reads
 * back equal.
 */
public final class KmlMissionWriter {

    private static final String NAMESPACE = "http://www.opengis.net/kml/2.2";

    private KmlMissionWriter() {
    }

    /** Writes {@code missions} to {@code file} in UTF-8, replacing it. */
    public static void write(List<Mission> missions, Path file) throws IOException {
        String text = toText(missions);
        try (Writer out = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            out.write(text);
        }
    }

    /** Writes {@code missions} to {@code out}, as {@link #write(List, Path)}. */
    public static void write(List<Mission> missions, Writer out) throws IOException {
        out.write(toText(missions));
    }

    /**
     * Returns {@code missions} as KML text.
     *
     * @throws IllegalArgumentException if there is no mission, or a mission has fewer than two
     *     positions to draw, since the reader would reject the file
     */
    public static String toText(List<Mission> missions) {
        if (missions.isEmpty()) {
            throw new IllegalArgumentException("no mission to write");
        }
        StringWriter out = new StringWriter();
        out.write("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        out.write("<kml xmlns=\"" + NAMESPACE + "\">\n");
        out.write("  <Document>\n");
        out.write("    <name>mbcap missions</name>\n");
        for (int i = 0; i < missions.size(); i++) {
            writePlacemark(out, i, path(missions.get(i), i));
        }
        out.write("  </Document>\n");
        out.write("</kml>\n");
        return out.toString();
    }

    private static List<GeoPoint> path(Mission mission, int index) {
        List<GeoPoint> points = new ArrayList<>();
        for (MissionItem item : mission.items()) {
            if (item.command() != MissionCommand.LAND
                    && item.command() != MissionCommand.RETURN_TO_LAUNCH) {
                points.add(item.position());
            }
        }
        if (points.size() < KmlCoordinates.MINIMUM_POINTS) {
            throw new IllegalArgumentException("mission " + index + " has " + points.size()
                    + " positions; a KML path needs at least " + KmlCoordinates.MINIMUM_POINTS);
        }
        return points;
    }

    private static void writePlacemark(StringWriter out, int index, List<GeoPoint> points) {
        out.write("    <Placemark>\n");
        out.write("      <name>UAV " + index + "</name>\n");
        out.write("      <LineString>\n");
        out.write("        <altitudeMode>relativeToGround</altitudeMode>\n");
        out.write("        <coordinates>\n");
        for (GeoPoint point : points) {
            out.write("          " + NumberText.format(point.longitudeDeg()) + ","
                    + NumberText.format(point.latitudeDeg()) + ","
                    + NumberText.format(point.altitude()) + "\n");
        }
        out.write("        </coordinates>\n");
        out.write("      </LineString>\n");
        out.write("    </Placemark>\n");
    }
}
