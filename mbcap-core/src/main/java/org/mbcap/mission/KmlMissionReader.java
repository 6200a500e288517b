package org.mbcap.mission;

import java.io.CharConversionException;
import java.io.IOException;
import java.io.InputStream;
import java.io.Reader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import org.mbcap.geo.GeoPoint;
import org.mbcap.mission.KmlLineStrings.LineString;

/**
 * Reads Google Earth and QGroundControl KML files in which every {@code <LineString>} is the
 * path of one UAV (reference §9.2), honouring the path's {@code <altitudeMode>} (KML 2.2
 * §10.7.3.4):
 * <ul>
 * <li>relativeToGround: altitudes are above home. The first coordinate becomes the take-off at
 *     that position, every later one a waypoint, in frame GLOBAL_RELATIVE_ALT; KML has no home,
 *     so {@link Mission#home()} is empty and home is the first coordinate.
 * <li>clampToGround (KML's default, what Google Earth writes for a path drawn on the map): the
 *     altitudes are ignored, as Google Earth draws the path on the ground; the path is flown at
 *     the minimum altitude.
 * <li>absolute: altitudes are above mean sea level. The first coordinate is home, on the
 *     ground, as QGroundControl's KML export starts its flight path
 *     ({@code KMLPlanDomDocument::_addFlightPath}); the take-off climbs there to the second
 *     coordinate's height and the later coordinates are waypoints in frame GLOBAL (AMSL).
 * </ul>
 * The {@link KmlMissionOptions} raise low altitudes, set the hover delay and may append a LAND
 * or RTL. What the reader changes (altitudes raised or ignored) is said in the mission's
 * warnings, one line per path.
 *
 * <p>Differs from ArduSim: ArduSim reads every altitude as relative, whatever the mode, and has
 * an altitude override (KMLOVERRIDEALTITUDE), which mbcap does not.
 */
public final class KmlMissionReader {

    private static final GeoPoint NO_POSITION = new GeoPoint(0, 0, 0);
    private static final Pattern UNBOUND_PREFIX =
            Pattern.compile("#(Element|Attribute)PrefixUnbound\\?[^&]*&([^&]+)");

    private final KmlMissionOptions options;

    /** Creates a reader with {@link KmlMissionOptions#DEFAULTS}. */
    public KmlMissionReader() {
        this(KmlMissionOptions.DEFAULTS);
    }

    /** Creates a reader that turns paths into missions as {@code options} say. */
    public KmlMissionReader(KmlMissionOptions options) {
        this.options = Objects.requireNonNull(options, "options");
    }

    /** Reads one mission per {@code <LineString>} in {@code file}, in document order. */
    public List<Mission> read(Path file) throws MissionFormatException {
        return missions(file, scan(file));
    }

    /**
     * Reads one mission per {@code <LineString>} from {@code in} (encoding from the XML
     * declaration), naming it {@code name} in errors. Does not close {@code in}.
     */
    public List<Mission> read(String name, InputStream in) throws MissionFormatException {
        Path file = Path.of(name);
        return missions(file, scan(file, factory -> factory.createXMLStreamReader(in)));
    }

    /** Reads one mission per {@code <LineString>} from {@code in}. Does not close {@code in}. */
    public List<Mission> read(String name, Reader in) throws MissionFormatException {
        Path file = Path.of(name);
        return missions(file, scan(file, factory -> factory.createXMLStreamReader(in)));
    }

    /** Reads the mission of a file that holds exactly one {@code <LineString>}. */
    public Mission readSingle(Path file) throws MissionFormatException {
        return single(file, scan(file));
    }

    /** Reads the mission of a stream that holds exactly one {@code <LineString>}. */
    public Mission readSingle(String name, InputStream in) throws MissionFormatException {
        Path file = Path.of(name);
        return single(file, scan(file, factory -> factory.createXMLStreamReader(in)));
    }

    /** Reads the mission of characters that hold exactly one {@code <LineString>}. */
    public Mission readSingle(String name, Reader in) throws MissionFormatException {
        Path file = Path.of(name);
        return single(file, scan(file, factory -> factory.createXMLStreamReader(in)));
    }

    private KmlLineStrings.Scan scan(Path file) throws MissionFormatException {
        try (InputStream in = Files.newInputStream(file)) {
            return scan(file, factory -> factory.createXMLStreamReader(in));
        } catch (IOException e) {
            throw MissionFormatException.cannotRead(file, e);
        }
    }

    /** Opens the input, bytes or characters, with the given factory. */
    @FunctionalInterface
    private interface Opener {
        XMLStreamReader open(XMLInputFactory factory) throws XMLStreamException;
    }

    private static KmlLineStrings.Scan scan(Path file, Opener opener)
            throws MissionFormatException {
        XMLStreamReader xml = null;
        try {
            xml = opener.open(KmlLineStrings.safeFactory());
            return KmlLineStrings.scan(file, xml);
        } catch (XMLStreamException e) {
            throw notXml(file, e, xml);
        } finally {
            close(xml);
        }
    }

    private static MissionFormatException notXml(Path file, XMLStreamException e,
            XMLStreamReader xml) {
        if (e.getNestedException() instanceof IOException io
                && !(io instanceof CharConversionException)) {
            return MissionFormatException.cannotRead(file, io);
        }
        int line = e.getLocation() != null ? e.getLocation().getLineNumber() : 0;
        if (line <= 0 && xml != null) {
            line = xml.getLocation().getLineNumber();
        }
        // The JDK's message starts with "ParseError at [row,col]:[r,c]\nMessage: ".
        String message = String.valueOf(e.getMessage());
        int start = message.indexOf("Message: ");
        String reason = start >= 0 ? message.substring(start + "Message: ".length()) : message;
        // For an unbound prefix the JDK gives only a key into the Namespaces spec.
        Matcher unbound = UNBOUND_PREFIX.matcher(reason);
        if (unbound.find()) {
            reason = "the prefix of " + unbound.group(1).toLowerCase(Locale.ROOT) + " "
                    + unbound.group(2) + " is not bound to a namespace (xmlns:...)";
        }
        return new MissionFormatException(file, line, "not well-formed XML: " + reason, e);
    }

    private static void close(XMLStreamReader xml) {
        if (xml == null) {
            return;
        }
        try {
            xml.close();
        } catch (XMLStreamException ignored) {
            // Closing frees parser state only; the input stays open and was read to its end.
        }
    }

    private List<Mission> missions(Path file, KmlLineStrings.Scan scan)
            throws MissionFormatException {
        if (scan.paths().isEmpty()) {
            throw new MissionFormatException(file, scan.endLine(),
                    "no <LineString> in the file; draw each UAV's path as a path in Google Earth");
        }
        List<Mission> missions = new ArrayList<>(scan.paths().size());
        for (LineString path : scan.paths()) {
            missions.add(mission(file, path));
        }
        return missions;
    }

    private Mission single(Path file, KmlLineStrings.Scan scan) throws MissionFormatException {
        if (scan.paths().size() > 1) {
            throw new MissionFormatException(file, scan.paths().get(1).line(),
                    "expected one <LineString> (one UAV), found " + scan.paths().size());
        }
        return missions(file, scan).get(0);
    }

    /** Turns one path into a mission (reference §9.2, simulation variant). */
    private Mission mission(Path file, LineString path) throws MissionFormatException {
        String mode = path.altitudeMode().isEmpty() ? "clampToGround" : path.altitudeMode();
        List<String> warnings = new ArrayList<>();
        List<MissionItem> items = new ArrayList<>(path.points().size() + 1);
        Optional<GeoPoint> home = Optional.empty();
        List<GeoPoint> points = path.points();
        String where = file + ":" + path.line() + ": ";
        switch (mode) {
            case "relativeToGround" -> {
                relative(points, items);
                if (points.stream().anyMatch(p -> p.altitude() < options.minimumAltitude())) {
                    warnings.add(where + "altitudes below " + metres(options.minimumAltitude())
                            + " above home are raised to it (the KML minimum altitude)");
                }
            }
            case "clampToGround" -> {
                List<GeoPoint> ground = new ArrayList<>(points.size());
                for (GeoPoint p : points) {
                    ground.add(new GeoPoint(p.latitudeDeg(), p.longitudeDeg(), 0));
                }
                relative(ground, items);
                warnings.add(where + "altitudeMode clampToGround" + (path.altitudeMode()
                        .isEmpty() ? " (the KML default)" : "") + ": the path lies on the"
                        + " ground" + (points.stream().anyMatch(p -> p.altitude() != 0)
                        ? " and its altitudes are ignored" : "") + "; it is flown at "
                        + metres(options.minimumAltitude()) + " above home (the KML minimum"
                        + " altitude); give <altitudeMode>relativeToGround</altitudeMode> or"
                        + " absolute to fly other altitudes");
            }
            case "absolute" -> {
                GeoPoint ground = points.get(0);
                home = Optional.of(ground);
                absolute(ground, points, items, warnings, where);
            }
            case "relativeToSeaFloor", "clampToSeaFloor" -> throw new MissionFormatException(
                    file, path.modeLine(), "altitudeMode " + mode + " measures from the sea"
                    + " floor; a copter path needs relativeToGround, clampToGround or absolute");
            default -> throw new MissionFormatException(file, path.modeLine(), "altitudeMode "
                    + MissionFormatException.quote(mode) + " is none of relativeToGround,"
                    + " clampToGround and absolute");
        }
        switch (options.missionEnd()) {
            case LAND -> items.add(end(MissionCommand.LAND));
            case RTL -> items.add(end(MissionCommand.RETURN_TO_LAUNCH));
            case UNMODIFIED -> {
                // Reference §9.2: the default appends nothing.
            }
        }
        return new Mission(home, items, Optional.empty(), warnings);
    }

    /** Adds the take-off at the first point and a waypoint at each later one, above home. */
    private void relative(List<GeoPoint> points, List<MissionItem> items) {
        items.add(MissionItem.of(MissionCommand.TAKEOFF, MissionFrame.GLOBAL_RELATIVE_ALT,
                raised(points.get(0))));
        for (GeoPoint point : points.subList(1, points.size())) {
            items.add(new MissionItem(MissionCommand.WAYPOINT, MissionFrame.GLOBAL_RELATIVE_ALT,
                    raised(point), options.waypointDelay(), 0, 0, 0, true));
        }
    }

    /**
     * Adds a take-off at home to the second point's height above home, then a waypoint in frame
     * GLOBAL at each later point, none lower than the minimum altitude above home.
     */
    private void absolute(GeoPoint ground, List<GeoPoint> points, List<MissionItem> items,
            List<String> warnings, String where) {
        double lowest = ground.altitude() + options.minimumAltitude();
        double climb = Math.max(options.minimumAltitude(),
                points.get(1).altitude() - ground.altitude());
        items.add(MissionItem.of(MissionCommand.TAKEOFF, MissionFrame.GLOBAL_RELATIVE_ALT,
                new GeoPoint(ground.latitudeDeg(), ground.longitudeDeg(), climb)));
        boolean raised = false;
        for (GeoPoint point : points.subList(1, points.size())) {
            double alt = point.altitude();
            if (alt < lowest) {
                alt = lowest;
                raised = true;
            }
            items.add(new MissionItem(MissionCommand.WAYPOINT, MissionFrame.GLOBAL,
                    new GeoPoint(point.latitudeDeg(), point.longitudeDeg(), alt),
                    options.waypointDelay(), 0, 0, 0, true));
        }
        warnings.add(where + "altitudeMode absolute: home is the first coordinate, on the"
                + " ground at " + metres(ground.altitude()) + " above sea level, and the path is"
                + " flown at its altitudes above sea level"
                + (raised ? "; those below " + metres(options.minimumAltitude())
                        + " above home are raised to it" : ""));
    }

    private static String metres(double value) {
        return NumberText.format(value) + " m";
    }

    /** Returns the KML end item: all zeros and autocontinue off, as ArduSim appends it. */
    private static MissionItem end(MissionCommand command) {
        return new MissionItem(command, MissionFrame.GLOBAL_RELATIVE_ALT, NO_POSITION,
                0, 0, 0, 0, false);
    }

    private GeoPoint raised(GeoPoint point) {
        if (point.altitude() >= options.minimumAltitude()) {
            return point;
        }
        return new GeoPoint(point.latitudeDeg(), point.longitudeDeg(), options.minimumAltitude());
    }
}
