package org.mbcap.mission;

import java.io.IOException;
import java.io.StringWriter;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.mbcap.geo.GeoPoint;

/**
 * Writes missions as QGroundControl {@code QGC WPL 110} text (reference §9.1), tab-separated as
 * QGC writes it, with numbers that {@link QgcWplReader} reads back exactly.
 *
 * <p>The mission is written as it is: one that breaks the rules of §9.1 (say, no take-off
 * first) is written, and {@link QgcWplReader} rejects it when it is read back.
 */
public final class QgcWplWriter {

    private static final String LINE_END = "\n";

    private QgcWplWriter() {
    }

    /**
     * Writes {@code mission} to {@code file}, replacing it.
     *
     * <p>The home line is the mission's home, or, without one, the first item's position at
     * altitude 0 (the format needs a home line).
     */
    public static void write(Mission mission, Path file) throws IOException {
        try (Writer out = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            write(mission, out);
        }
    }

    /** Writes {@code mission} to {@code out}, as {@link #write(Mission, Path)}. */
    public static void write(Mission mission, Writer out) throws IOException {
        out.write(QgcWplReader.HEADER + LINE_END);
        GeoPoint first = mission.items().get(0).position();
        GeoPoint home = mission.home().orElseGet(
                () -> new GeoPoint(first.latitudeDeg(), first.longitudeDeg(), 0));
        // Home as QGC writes it: current = 1, frame GLOBAL, command NAV_WAYPOINT.
        writeLine(out, 0, true, MissionItem.of(MissionCommand.WAYPOINT, MissionFrame.GLOBAL, home));
        int seq = 1;
        for (MissionItem item : mission.items()) {
            writeLine(out, seq, false, item);
            seq++;
        }
    }

    /** Returns {@code mission} as text, as {@link #write(Mission, Path)} would write it. */
    public static String toText(Mission mission) {
        StringWriter out = new StringWriter();
        try {
            write(mission, out);
        } catch (IOException e) {
            // A StringWriter does not fail.
            throw new UncheckedIOException(e);
        }
        return out.toString();
    }

    private static void writeLine(Writer out, int seq, boolean current, MissionItem item)
            throws IOException {
        GeoPoint position = item.position();
        String line = String.join("\t",
                Integer.toString(seq),
                current ? "1" : "0",
                Integer.toString(item.frame().id()),
                Integer.toString(item.command().id()),
                NumberText.format(item.param1()),
                NumberText.format(item.param2()),
                NumberText.format(item.param3()),
                NumberText.format(item.param4()),
                NumberText.format(position.latitudeDeg()),
                NumberText.format(position.longitudeDeg()),
                NumberText.format(position.altitude()),
                item.autocontinue() ? "1" : "0");
        out.write(line + LINE_END);
    }
}
