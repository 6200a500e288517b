package org.mbcap.mission;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;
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
                "command " + id + " is not supported: " + refusal(id)));
    }

    /** Says why a command is refused: what it would do that the protocol cannot predict. */
    private static String refusal(int id) {
        return switch (id) {
            case 177 -> "DO_JUMP repeats part of the mission; the protocol predicts a mission"
                    + " flown once, in order (reference §9.1)";
            case 179 -> "DO_SET_HOME moves home, where RTL would fly";
            case 31 -> "LOITER_TO_ALT is not modelled; use a waypoint at that altitude";
            case 92, 94 -> "the copter would leave the planned path (guided or payload place)";
            case 84, 85 -> "a VTOL take-off or landing; plan it as a multicopter in"
                    + " QGroundControl";
            default -> "mbcap flies ArduCopter's navigation commands (16-22, 82, 93),"
                    + " DO_CHANGE_SPEED (178) and skips camera, gimbal, servo, ROI and condition"
                    + " items; anything else could change the path behind the protocol's back";
        };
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

    /** Holds the checked items and what the check warned about. */
    record Checked(List<MissionItem> items, List<String> warnings) {
    }

    /** Checks the items of a mission that must start with a take-off. */
    static Checked check(Path file, List<LocatedItem> items, int endLine)
            throws MissionFormatException {
        return check(file, items, endLine, false);
    }

    /**
     * Checks the order of commands (reference §9.1, with what ArduCopter's {@code ModeAuto} and
     * {@code AP_Mission} do): the first navigation item is a take-off, in frame
     * GLOBAL_RELATIVE_ALT and above 0 m, unless {@code guidedTakeoff} (the copter is flown up
     * in GUIDED before AUTO, so the mission starts in the air); then at least one more
     * navigation item; LAND or RETURN_TO_LAUNCH only as the last; nothing to fly after
     * LOITER_UNLIM. Passive items and speed changes that change nothing are kept and warned
     * about, one line each.
     *
     * @param endLine the line to blame when there is no item at all
     * @param guidedTakeoff whether a mission without a take-off item is accepted
     * @return the items without their lines, and the warnings
     */
    static Checked check(Path file, List<LocatedItem> items, int endLine, boolean guidedTakeoff)
            throws MissionFormatException {
        if (items.isEmpty()) {
            throw new MissionFormatException(file, endLine,
                    "mission has no items; it must start with a take-off (command 22)");
        }
        List<Integer> navigation = new ArrayList<>();
        for (int i = 0; i < items.size(); i++) {
            if (items.get(i).item().command().isNavigation()) {
                navigation.add(i);
            }
        }
        if (navigation.isEmpty()) {
            throw new MissionFormatException(file, items.get(0).commandLine(),
                    "mission has no navigation item (take-off, waypoint, loiter, land)");
        }
        LocatedItem first = firstMove(items, navigation);
        boolean takeoff = first.item().command() == MissionCommand.TAKEOFF;
        if (takeoff) {
            checkTakeoff(file, first);
        } else if (!guidedTakeoff) {
            throw new MissionFormatException(file, first.commandLine(), "the first item after"
                    + " home must be a take-off (command 22), found command "
                    + first.item().command().describe() + ": ArduCopter refuses to start such a"
                    + " mission on the ground (\"Auto: Missing Takeoff Cmd\"); add a take-off,"
                    + " or ask for a GUIDED take-off first (scenario \"takeoff\", mbcap-uav"
                    + " \"takeoffAltitude\")");
        }
        if (takeoff && navigation.size() == 1) {
            throw new MissionFormatException(file, first.commandLine(),
                    "mission needs at least one waypoint after the take-off");
        }
        List<String> warnings = new ArrayList<>();
        LocatedItem unlimited = null;
        int lastNavigation = navigation.get(navigation.size() - 1);
        for (int i = 0; i < items.size(); i++) {
            LocatedItem located = items.get(i);
            MissionCommand command = located.item().command();
            switch (command.role()) {
                case PASSIVE -> warnings.add(warning(file, located, "command "
                        + command.describe() + " skipped by the simulator and the protocol: it"
                        + " moves nothing"));
                case SPEED -> speedWarning(file, located).ifPresent(warnings::add);
                case NAVIGATION -> {
                    if (unlimited != null) {
                        throw new MissionFormatException(file, located.commandLine(),
                                "command " + command.describe() + " is never flown: ArduCopter"
                                        + " holds for ever at the LOITER_UNLIM on line "
                                        + unlimited.commandLine());
                    }
                    checkLater(file, located, located == first, i == lastNavigation);
                    if (command == MissionCommand.LOITER_UNLIMITED) {
                        unlimited = located;
                    }
                }
            }
        }
        List<MissionItem> plain = new ArrayList<>(items.size());
        for (LocatedItem located : items) {
            plain.add(located.item());
        }
        return new Checked(plain, warnings);
    }

    /** Returns the first navigation item that moves: NAV_DELAY is skipped, as ArduCopter does. */
    private static LocatedItem firstMove(List<LocatedItem> items, List<Integer> navigation) {
        for (int i : navigation) {
            if (items.get(i).item().command() != MissionCommand.DELAY) {
                return items.get(i);
            }
        }
        return items.get(navigation.get(0));
    }

    /** Formats one warning as {@code file:line: what}. */
    static String warning(Path file, LocatedItem item, String what) {
        return file + ":" + item.commandLine() + ": " + what;
    }

    /** Warns about a DO_CHANGE_SPEED that ArduCopter ignores ({@code do_change_speed}). */
    private static Optional<String> speedWarning(Path file, LocatedItem located) {
        MissionItem item = located.item();
        if (!(item.param2() > 0)) {
            return Optional.of(warning(file, located, "DO_CHANGE_SPEED to "
                    + item.param2() + " m/s changes nothing (ArduCopter ignores a speed <= 0)"));
        }
        int type = (int) item.param1();
        if (type != item.param1() || type < 0 || type > 3) {
            return Optional.of(warning(file, located, "DO_CHANGE_SPEED of speed type "
                    + item.param1() + " changes nothing (ArduCopter knows types 0-3)"));
        }
        return Optional.empty();
    }

    private static void checkTakeoff(Path file, LocatedItem first) throws MissionFormatException {
        MissionItem item = first.item();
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

    private static void checkLater(Path file, LocatedItem later, boolean first, boolean last)
            throws MissionFormatException {
        MissionItem item = later.item();
        MissionCommand command = item.command();
        switch (command) {
            case LAND, RETURN_TO_LAUNCH -> {
                if (!last) {
                    throw new MissionFormatException(file, later.commandLine(),
                            "command " + command.describe() + " is allowed only as the last"
                                    + " navigation item: the protocol predicts no flight after"
                                    + " a landing");
                }
            }
            case TAKEOFF -> {
                if (!first) {
                    throw new MissionFormatException(file, later.commandLine(),
                            "command " + command.describe() + " is allowed only as the first"
                                    + " item");
                }
            }
            case DELAY -> {
                if (item.param1() < 0) {
                    throw new MissionFormatException(file, later.commandLine(), "NAV_DELAY"
                            + " until a time of day (param1 -1) is not supported; give the"
                            + " delay in seconds in param1");
                }
            }
            case LOITER_TURNS -> {
                if (item.param1() < 0) {
                    throw new MissionFormatException(file, later.commandLine(),
                            "LOITER_TURNS needs param1 >= 0 turns, found " + item.param1());
                }
            }
            default -> {
                // Waypoints and loiters are accepted anywhere after the take-off.
            }
        }
    }

    private static String describe(MissionFrame frame) {
        return frame.id() + " (" + frame + ")";
    }

    private static String describe(MissionFrame[] frames) {
        return Arrays.stream(frames).map(MissionRules::describe)
                .collect(Collectors.joining(", "));
    }
}
