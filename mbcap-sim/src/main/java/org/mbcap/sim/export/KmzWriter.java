package org.mbcap.sim.export;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.zip.ZipEntry;
import java.util.zip.ZipOutputStream;
import javax.xml.stream.XMLOutputFactory;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamWriter;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.log.AtomicFiles;

/**
 * Writes a run for Google Earth: a KMZ (zip) holding one {@code doc.kml} in KML 2.2 (OGC
 * 07-147r2), with the reference's flown-path and mission styles (§8).
 *
 * <p>Folder "Flown paths": one Placemark "UAV &lt;id&gt;" per UAV, a LineString with extrude 0,
 * altitudeMode absolute, consecutive repeated positions dropped (a Point if only one is left),
 * width 4, colours taken in turn from the reference's list {@link
 * #COLOURS} ({@code aabbggrr}). Folder "Planned paths": the missions, width 1, clampToGround;
 * KML has no dash style, so each mission is drawn dashed as a MultiGeometry of short pieces (at
 * most {@value #MAX_DASHES} a mission). Folder "Events": the markers as Points. Differs from
 * ArduSim: the reference writes flown paths and missions into two KMZ files; here they are two
 * folders of one, which Google Earth lets the user toggle.
 */
public final class KmzWriter {

    /** The reference's colour cycle for UAV paths, KML {@code aabbggrr}. */
    public static final List<String> COLOURS = List.of("ff000000", "ffff0000", "ff0000ff",
            "ff00ff00", "ffffff00", "ffff00ff", "ff00a5ff", "ffcbc0ff", "ff00ffff");

    /** The KML 2.2 namespace. */
    public static final String KML_NAMESPACE = "http://www.opengis.net/kml/2.2";

    static final int MAX_DASHES = 200;
    private static final double MIN_DASH_PERIOD = 10.0;
    private static final String ICON =
            "http://maps.google.com/mapfiles/kml/shapes/placemark_circle.png";

    private KmzWriter() {
    }

    /** Writes the KMZ to {@code file}, replacing it. */
    public static void write(String name, List<UavTrack> tracks, List<Marker> markers,
            GeoReference geo, Path file) throws IOException {
        AtomicFiles.write(file, out -> write(name, tracks, markers, geo, out), false);
    }

    /**
     * Writes the KMZ to {@code out}, which is left open (the zip is finished).
     *
     * @param name the document name Google Earth shows
     */
    public static void write(String name, List<UavTrack> tracks, List<Marker> markers,
            GeoReference geo, OutputStream out) throws IOException {
        ZipOutputStream zip = new ZipOutputStream(out);
        zip.putNextEntry(new ZipEntry("doc.kml"));
        // Buffered: the XML writer hands over a few bytes at a time, and each write into the
        // deflater is a native call; unbuffered, a 1000-UAV run spent 17 s here.
        BufferedOutputStream buffered = new BufferedOutputStream(zip, 1 << 16);
        try {
            XMLStreamWriter xml = XMLOutputFactory.newFactory()
                    .createXMLStreamWriter(buffered, "UTF-8");
            new Document(xml, geo).write(name, tracks, markers);
            xml.flush();
            buffered.flush();
        } catch (XMLStreamException e) {
            throw new IOException("cannot write KML: " + e.getMessage(), e);
        }
        zip.closeEntry();
        zip.finish();
    }

    /** The KML document under construction; one per call. */
    private static final class Document {
        private final XMLStreamWriter xml;
        private final GeoReference geo;

        Document(XMLStreamWriter xml, GeoReference geo) {
            this.xml = xml;
            this.geo = geo;
        }

        void write(String name, List<UavTrack> tracks, List<Marker> markers)
                throws XMLStreamException {
            xml.writeStartDocument("UTF-8", "1.0");
            xml.writeCharacters("\n");
            xml.setDefaultNamespace(KML_NAMESPACE);
            xml.writeStartElement("kml");
            xml.writeDefaultNamespace(KML_NAMESPACE);
            xml.writeStartElement("Document");
            element("name", name);
            styles();
            folder("Flown paths");
            for (int i = 0; i < tracks.size(); i++) {
                flown(tracks.get(i), i);
            }
            xml.writeEndElement();
            folder("Planned paths");
            for (int i = 0; i < tracks.size(); i++) {
                planned(tracks.get(i), i);
            }
            xml.writeEndElement();
            folder("Events");
            for (Marker m : markers) {
                marker(m);
            }
            xml.writeEndElement();
            xml.writeEndElement();
            xml.writeEndElement();
            xml.writeCharacters("\n");
            xml.writeEndDocument();
        }

        private void styles() throws XMLStreamException {
            for (int i = 0; i < COLOURS.size(); i++) {
                lineStyle("flown-" + i, COLOURS.get(i), 4);
                lineStyle("planned-" + i, COLOURS.get(i), 1);
            }
            for (MarkerKind kind : MarkerKind.values()) {
                newline();
                xml.writeStartElement("Style");
                xml.writeAttribute("id", styleId(kind));
                xml.writeStartElement("IconStyle");
                element("color", kmlColour(Palette.marker(kind)));
                element("colorMode", "normal");
                element("scale", "1.1");
                xml.writeStartElement("Icon");
                element("href", ICON);
                xml.writeEndElement();
                xml.writeEndElement();
                xml.writeEndElement();
            }
        }

        private void lineStyle(String id, String colour, int width) throws XMLStreamException {
            newline();
            xml.writeStartElement("Style");
            xml.writeAttribute("id", id);
            xml.writeStartElement("LineStyle");
            element("color", colour);
            element("colorMode", "normal");
            element("width", Integer.toString(width));
            xml.writeEndElement();
            xml.writeEndElement();
        }

        private void folder(String name) throws XMLStreamException {
            newline();
            xml.writeStartElement("Folder");
            element("name", name);
        }

        private void flown(UavTrack track, int index) throws XMLStreamException {
            placemarkStart(track, "Flown path, " + track.label(),
                    "#flown-" + index % COLOURS.size());
            List<UtmPoint> path = new ArrayList<>(track.flown().size());
            for (TrackPoint p : track.flown()) {
                if (path.isEmpty() || !path.get(path.size() - 1).equals(p.position())) {
                    path.add(p.position());
                }
            }
            xml.writeStartElement(path.size() == 1 ? "Point" : "LineString");
            if (path.size() != 1) {
                element("extrude", "0");
            }
            element("altitudeMode", "absolute");
            xml.writeStartElement("coordinates");
            for (int i = 0; i < path.size(); i++) {
                coordinate(path.get(i), i == 0);
            }
            xml.writeEndElement();
            xml.writeEndElement();
            xml.writeEndElement();
        }

        private void planned(UavTrack track, int index) throws XMLStreamException {
            placemarkStart(track, "Planned path, " + track.label() + ", planned speed "
                    + Decimals.trimmed(track.plannedSpeed(), 2) + " m/s",
                    "#planned-" + index % COLOURS.size());
            double length = 0;
            for (int i = 1; i < track.plannedPath().size(); i++) {
                length += track.plannedPath().get(i - 1).distance2d(track.plannedPath().get(i));
            }
            double period = Math.max(MIN_DASH_PERIOD, length / MAX_DASHES);
            xml.writeStartElement("MultiGeometry");
            for (List<UtmPoint> dash : Dashes.of(track.plannedPath(), period / 2, period / 2)) {
                xml.writeStartElement("LineString");
                element("tessellate", "1");
                element("altitudeMode", "clampToGround");
                xml.writeStartElement("coordinates");
                for (int i = 0; i < dash.size(); i++) {
                    coordinate(dash.get(i), i == 0);
                }
                xml.writeEndElement();
                xml.writeEndElement();
            }
            xml.writeEndElement();
            xml.writeEndElement();
        }

        private void placemarkStart(UavTrack track, String description, String style)
                throws XMLStreamException {
            newline();
            xml.writeStartElement("Placemark");
            element("name", "UAV " + track.id());
            element("description", description);
            element("styleUrl", style);
        }

        private void marker(Marker m) throws XMLStreamException {
            newline();
            xml.writeStartElement("Placemark");
            element("name", m.kind().label());
            element("description", m.describe());
            element("styleUrl", "#" + styleId(m.kind()));
            xml.writeStartElement("Point");
            element("altitudeMode", "absolute");
            xml.writeStartElement("coordinates");
            coordinate(m.position(), true);
            xml.writeEndElement();
            xml.writeEndElement();
            xml.writeEndElement();
        }

        private void coordinate(UtmPoint p, boolean first) throws XMLStreamException {
            GeoPoint g = geo.toGeo(p);
            xml.writeCharacters((first ? "" : " ") + Decimals.trimmed(g.longitudeDeg(), 8) + ','
                    + Decimals.trimmed(g.latitudeDeg(), 8) + ','
                    + Decimals.trimmed(g.altitude(), 3));
        }

        private void element(String name, String text) throws XMLStreamException {
            xml.writeStartElement(name);
            xml.writeCharacters(XmlText.clean(text));
            xml.writeEndElement();
        }

        private void newline() throws XMLStreamException {
            xml.writeCharacters("\n");
        }
    }

    private static String styleId(MarkerKind kind) {
        return "marker-" + kind.slug();
    }

    /** Converts {@code #rrggbb} to KML's opaque {@code ffbbggrr}. */
    static String kmlColour(String rgb) {
        return ("ff" + rgb.substring(5, 7) + rgb.substring(3, 5) + rgb.substring(1, 3))
                .toLowerCase(Locale.ROOT);
    }
}
