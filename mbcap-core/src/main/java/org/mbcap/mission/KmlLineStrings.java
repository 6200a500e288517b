package org.mbcap.mission;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import org.mbcap.geo.GeoPoint;

/**
 * Finds every {@code <LineString>} of a KML document, in document order and whatever its
 * namespace (Google Earth writes {@code http://www.opengis.net/kml/2.2}, older files
 * {@code http://earth.google.com/kml/2.x} or none), and parses its {@code <coordinates>}.
 */
final class KmlLineStrings {

    /**
     * Holds the positions of one {@code <LineString>} element, the line it starts on, and its
     * {@code <altitudeMode>} (KML 2.2 §10.7.3.4, or gx:altitudeMode) with the line of that
     * element; the mode is empty when the element is absent (KML's default, clampToGround).
     */
    record LineString(List<GeoPoint> points, int line, String altitudeMode, int modeLine) {
    }

    /** Holds the paths found and the last line of the document. */
    record Scan(List<LineString> paths, int endLine) {
    }

    private static final int OUTSIDE = -1;

    private final Path file;
    private final XMLStreamReader xml;
    private int lastLine = 1;

    private KmlLineStrings(Path file, XMLStreamReader xml) {
        this.file = file;
        this.xml = xml;
    }

    /**
     * Returns a StAX factory that neither reads a DTD nor resolves external entities, so a KML
     * file cannot make mbcap read other files or URLs (XXE).
     */
    static XMLInputFactory safeFactory() {
        XMLInputFactory factory = XMLInputFactory.newDefaultFactory();
        factory.setProperty(XMLInputFactory.SUPPORT_DTD, false);
        factory.setProperty(XMLInputFactory.IS_SUPPORTING_EXTERNAL_ENTITIES, false);
        factory.setProperty(XMLInputFactory.IS_NAMESPACE_AWARE, true);
        factory.setProperty(XMLInputFactory.IS_COALESCING, true);
        return factory;
    }

    /** Reads {@code xml} to its end and returns the paths of its line strings. */
    static Scan scan(Path file, XMLStreamReader xml) throws XMLStreamException,
            MissionFormatException {
        return new KmlLineStrings(file, xml).scan();
    }

    /** Returns the line the parser is at, or the last known one once it has none (at the end). */
    private int line() {
        int line = xml.getLocation().getLineNumber();
        if (line > 0) {
            lastLine = line;
        }
        return lastLine;
    }

    private Scan scan() throws XMLStreamException, MissionFormatException {
        List<LineString> paths = new ArrayList<>();
        // Depth below the current <LineString>, or OUTSIDE; only its direct <coordinates> count.
        int depth = OUTSIDE;
        int lineStringLine = 0;
        KmlCoordinates coordinates = null;
        List<GeoPoint> points = null;
        StringBuilder mode = null;
        String altitudeMode = "";
        int modeLine = 0;
        while (xml.hasNext()) {
            // The end of the previous event is where text of the next one starts.
            int before = line();
            int event = xml.next();
            int line = line();
            if (event == XMLStreamConstants.START_ELEMENT) {
                if (depth == OUTSIDE) {
                    if ("LineString".equals(xml.getLocalName())) {
                        depth = 0;
                        lineStringLine = line;
                        points = null;
                        altitudeMode = "";
                        modeLine = 0;
                    }
                } else {
                    depth++;
                    if (depth == 1 && "coordinates".equals(xml.getLocalName())) {
                        if (points != null) {
                            throw new MissionFormatException(file, line,
                                    "<LineString> has more than one <coordinates>");
                        }
                        coordinates = new KmlCoordinates(file, line);
                    } else if (depth == 1 && "altitudeMode".equals(xml.getLocalName())) {
                        mode = new StringBuilder();
                        modeLine = line;
                    }
                }
            } else if (isText(event) && depth == 1 && coordinates != null) {
                coordinates.append(xml.getText(), before);
            } else if (isText(event) && depth == 1 && mode != null) {
                mode.append(xml.getText());
            } else if (event == XMLStreamConstants.END_ELEMENT && depth != OUTSIDE) {
                if (depth == 1 && coordinates != null) {
                    points = coordinates.points();
                    coordinates = null;
                }
                if (depth == 1 && mode != null) {
                    altitudeMode = mode.toString().trim();
                    mode = null;
                }
                if (depth == 0) {
                    if (points == null) {
                        throw new MissionFormatException(file, lineStringLine,
                                "<LineString> has no <coordinates>");
                    }
                    paths.add(new LineString(points, lineStringLine, altitudeMode, modeLine));
                }
                depth--;
            }
        }
        return new Scan(paths, lastLine);
    }

    private static boolean isText(int event) {
        return event == XMLStreamConstants.CHARACTERS || event == XMLStreamConstants.CDATA
                || event == XMLStreamConstants.SPACE;
    }
}
