package org.mbcap.mission;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Collectors;
import org.mbcap.geo.GeoPoint;

/**
 * Checks what the QGroundControl readers read against the mission rules of reference §9.1, and
 * turns a broken rule into a {@link MissionFormatException} at the line that breaks it.
 */
final class MissionRules {

    private MissionRules() {
    }

    /**
     * Holds an item with the lines it came from: its command, its frame and its position. In a
     * text file all three are the item's line; in JSON they are the lines of the three tokens.
     */
    record LocatedItem(MissionItem item, int commandLine, int frameLine, int positionLine) {

        /** Creates an item read from one line. */
        LocatedItem(MissionItem item, int line) {
            this(item, line, line, line);
        }
    }

    /** Returns the accepted command with MAVLink id {@code id}, or rejects the file. */
    static MissionCommand command(int id, Path file, int line) throws MissionFormatException {
        return MissionCommand.fromId(id).orElseThrow(() -> new MissionFormatException(file, line,
                "command " + id + " is not supported; a mission holds a take-off (22), then"
                        + " waypoints (16) or spline waypoints (82), and may end with LAND (21)"
                        + " or RETURN_TO_LAUNCH (20) (reference §9.1)"));
    }

    /** Returns the accepted frame with MAVLink id {@code id}, or rejects the file. */
    static MissionFrame frame(int id, Path file, int line) throws MissionFormatException {
        return MissionFrame.fromId(id).orElseThrow(() -> new MissionFormatException(file, line,
                "frame " + id + " is not supported; expected one of "
                        + describe(MissionFrame.values())));
    }

    /**
     * Returns the position, or rejects the file if latitude or longitude is out of range (a
     * swapped latitude and longitude usually shows here).
     */
    static GeoPoint position(double latitudeDeg, double longitudeDeg, double altitude, Path file,
            int line) throws MissionFormatException {
        checkLatitude(latitudeDeg, file, line);
        checkLongitude(longitudeDeg, file, line);
        return new GeoPoint(latitudeDeg, longitudeDeg, altitude);
    }

    /** Rejects the file if {@code latitudeDeg} is outside -90..90. */
    static void checkLatitude(double latitudeDeg, Path file, int line)
            throws MissionFormatException {
        if (!(latitudeDeg >= -90 && latitudeDeg <= 90)) {
            throw new MissionFormatException(file, line,
                    "latitude " + latitudeDeg + " is outside -90..90 deg");
        }
    }

    /** Rejects the file if {@code longitudeDeg} is outside -180..180. */
    static void checkLongitude(double longitudeDeg, Path file, int line)
            throws MissionFormatException {
        if (!(longitudeDeg >= -180 && longitudeDeg <= 180)) {
            throw new MissionFormatException(file, line,
                    "longitude " + longitudeDeg + " is outside -180..180 deg");
        }
    }

    /**
     * Checks the order of commands (reference §9.1): a take-off first, in frame
     * GLOBAL_RELATIVE_ALT and above 0 m; then at least one more item; WAYPOINT or SPLINE_WAYPOINT
     * in the middle; and LAND or RETURN_TO_LAUNCH only as the last item.
     *
     * @param endLine the line to blame when there is no item at all
     * @return the items without their lines
     */
    static List<MissionItem> check(Path file, List<LocatedItem> items, int endLine)
            throws MissionFormatException {
        if (items.isEmpty()) {
            throw new MissionFormatException(file, endLine,
                    "mission has no items; it must start with a take-off (command 22)");
        }
        checkTakeoff(file, items.get(0));
        if (items.size() == 1) {
            throw new MissionFormatException(file, items.get(0).commandLine(),
                    "mission needs at least one waypoint after the take-off");
        }
        for (int i = 1; i < items.size(); i++) {
            checkLater(file, items.get(i), i == items.size() - 1);
        }
        List<MissionItem> plain = new ArrayList<>(items.size());
        for (LocatedItem located : items) {
            plain.add(located.item());
        }
        return plain;
    }

    private static void checkTakeoff(Path file, LocatedItem first) throws MissionFormatException {
        MissionItem item = first.item();
        if (item.command() != MissionCommand.TAKEOFF) {
            throw new MissionFormatException(file, first.commandLine(),
                    "the first item after home must be a take-off (command 22), found command "
                            + describe(item.command()));
        }
        if (item.frame() != MissionFrame.GLOBAL_RELATIVE_ALT) {
            throw new MissionFormatException(file, first.frameLine(),
                    "the take-off must use frame 3 (GLOBAL_RELATIVE_ALT), found frame "
                            + describe(item.frame()));
        }
        if (!(item.position().altitude() > 0)) {
            throw new MissionFormatException(file, first.positionLine(),
                    "the take-off altitude must be > 0 m, found " + item.position().altitude());
        }
    }

    private static void checkLater(Path file, LocatedItem later, boolean last)
            throws MissionFormatException {
        MissionCommand command = later.item().command();
        switch (command) {
            case WAYPOINT, SPLINE_WAYPOINT -> {
                // Accepted anywhere after the take-off.
            }
            case LAND, RETURN_TO_LAUNCH -> {
                if (!last) {
                    throw new MissionFormatException(file, later.commandLine(),
                            "command " + describe(command) + " is allowed only as the last item");
                }
            }
            case TAKEOFF -> throw new MissionFormatException(file, later.commandLine(),
                    "command " + describe(command) + " is allowed only as the first item");
        }
    }

    private static String describe(MissionCommand command) {
        return command.id() + " (" + command + ")";
    }

    private static String describe(MissionFrame frame) {
        return frame.id() + " (" + frame + ")";
    }

    private static String describe(MissionFrame[] frames) {
        return Arrays.stream(frames).map(MissionRules::describe)
                .collect(Collectors.joining(", "));
    }
}
