package org.mbcap.mission;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.OptionalDouble;
import org.mbcap.geo.GeoPoint;

/**
 * Collects the text of one KML {@code <coordinates>} element and parses it into positions,
 * rejecting a bad tuple at the line it is on.
 *
 * <p>The text is whitespace-separated {@code longitude,latitude[,altitude]} tuples (altitude
 * default 0). The XML parser may hand the text over in several pieces (around a comment, say);
 * each piece comes with the line it starts on, so tuple lines stay exact.
 */
final class KmlCoordinates {

    /** A KML path needs a start and at least one more point (reference §9.2). */
    static final int MINIMUM_POINTS = 2;

    private final Path file;
    private final int elementLine;
    private final StringBuilder text = new StringBuilder();
    private final List<int[]> pieceStarts = new ArrayList<>();

    /** Starts collecting for the {@code <coordinates>} element on {@code elementLine}. */
    KmlCoordinates(Path file, int elementLine) {
        this.file = file;
        this.elementLine = elementLine;
    }

    /** Adds a piece of the element's text that starts on {@code startLine}. */
    void append(String piece, int startLine) {
        pieceStarts.add(new int[] {text.length(), startLine});
        text.append(piece);
    }

    /** Parses the collected text; needs at least {@link #MINIMUM_POINTS} tuples. */
    List<GeoPoint> points() throws MissionFormatException {
        List<GeoPoint> points = new ArrayList<>();
        int line = elementLine;
        int piece = 0;
        int tupleStart = -1;
        int tupleLine = line;
        for (int i = 0; i <= text.length(); i++) {
            while (piece < pieceStarts.size() && pieceStarts.get(piece)[0] == i) {
                line = pieceStarts.get(piece)[1];
                piece++;
            }
            boolean separator = i == text.length() || isXmlWhitespace(text.charAt(i));
            if (separator && tupleStart >= 0) {
                points.add(tuple(text.substring(tupleStart, i), tupleLine));
                tupleStart = -1;
            } else if (!separator && tupleStart < 0) {
                tupleStart = i;
                tupleLine = line;
            }
            if (i < text.length() && text.charAt(i) == '\n') {
                line++;
            }
        }
        if (points.size() < MINIMUM_POINTS) {
            throw new MissionFormatException(file, elementLine, "<coordinates> needs at least "
                    + MINIMUM_POINTS + " longitude,latitude[,altitude] tuples, found "
                    + points.size());
        }
        return points;
    }

    private GeoPoint tuple(String tuple, int line) throws MissionFormatException {
        String[] parts = tuple.split(",", -1);
        // An empty part is usually a space after a comma, which splits one tuple in two.
        if (parts.length < 2 || parts.length > 3 || List.of(parts).contains("")) {
            throw new MissionFormatException(file, line, "coordinate "
                    + MissionFormatException.quote(tuple)
                    + " must be longitude,latitude[,altitude] without spaces");
        }
        double longitude = number(parts[0], "longitude", tuple, line);
        double latitude = number(parts[1], "latitude", tuple, line);
        double altitude = parts.length == 3 ? number(parts[2], "altitude", tuple, line) : 0;
        return MissionRules.position(latitude, longitude, altitude, file, line);
    }

    private double number(String text, String what, String tuple, int line)
            throws MissionFormatException {
        OptionalDouble value = NumberText.decimal(text);
        if (value.isEmpty()) {
            throw new MissionFormatException(file, line, what + " in coordinate "
                    + MissionFormatException.quote(tuple) + " must be a finite decimal number");
        }
        return value.getAsDouble();
    }

    private static boolean isXmlWhitespace(char c) {
        return c == ' ' || c == '\t' || c == '\n' || c == '\r';
    }
}
