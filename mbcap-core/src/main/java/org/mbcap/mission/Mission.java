package org.mbcap.mission;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import org.mbcap.geo.GeoPoint;

/**
 * Holds a mission as read from a file: the planned home, the items without home, the planned
 * speed if the file states one, and what the reader warned about.
 *
 * <p>The record checks only its structure. The rules on which command may come where (reference
 * §9.1) are checked by the readers, which can name the file and line that breaks them. Every
 * item of the file is kept, passive ones (camera, ROI, ...) included, so that the deployment
 * jar uploads what the file says; the simulator and the protocol skip what moves nothing.
 *
 * @param home the home position of the file (QGC WPL seq 0, {@code .plan} plannedHomePosition,
 *     the first point of an absolute KML path); empty for other KML, which has none
 * @param items the mission items in order, home excluded; never empty
 * @param plannedSpeed the planned ground speed [m/s] ({@code .plan} hoverSpeed), if any; the
 *     beacon carries it as pspeed (paper §4.3)
 * @param warnings one line per thing the reader skipped or changed, each {@code file:line:
 *     what}, for the user to read before the flight
 */
public record Mission(Optional<GeoPoint> home, List<MissionItem> items,
        Optional<Double> plannedSpeed, List<String> warnings) {

    /** Copies the lists and checks that there is at least one item and the speed is positive. */
    public Mission {
        Objects.requireNonNull(home, "home");
        Objects.requireNonNull(plannedSpeed, "plannedSpeed");
        items = List.copyOf(items);
        warnings = List.copyOf(warnings);
        if (items.isEmpty()) {
            throw new IllegalArgumentException("a mission needs at least one item");
        }
        plannedSpeed.ifPresent(speed -> {
            if (!(speed > 0 && Double.isFinite(speed))) {
                throw new IllegalArgumentException("planned speed must be > 0 m/s: " + speed);
            }
        });
    }

    /** Creates a mission without warnings. */
    public Mission(Optional<GeoPoint> home, List<MissionItem> items,
            Optional<Double> plannedSpeed) {
        this(home, items, plannedSpeed, List.of());
    }

    /** Creates a mission without home and without planned speed, as KML gives. */
    public Mission(List<MissionItem> items) {
        this(Optional.empty(), items, Optional.empty());
    }

    /**
     * Tells whether the first navigation item is a take-off, which ArduCopter needs to start
     * a mission on the ground ({@code AP_Mission::starts_with_takeoff_cmd}, NAV_DELAY
     * skipped as there).
     */
    public boolean startsWithTakeoff() {
        for (MissionItem item : items) {
            if (item.command() == MissionCommand.TAKEOFF) {
                return true;
            }
            if (item.command().isNavigation() && item.command() != MissionCommand.DELAY) {
                return false;
            }
        }
        return false;
    }

    /** Returns the last navigation item (a mission always has one once read). */
    public Optional<MissionItem> lastNavigation() {
        for (int i = items.size() - 1; i >= 0; i--) {
            if (items.get(i).command().isNavigation()) {
                return Optional.of(items.get(i));
            }
        }
        return Optional.empty();
    }

    /** Tells whether the mission ends on the ground by itself: its last move is LAND or RTL. */
    public boolean endsOnGround() {
        return lastNavigation().map(i -> i.command() == MissionCommand.LAND
                || i.command() == MissionCommand.RETURN_TO_LAUNCH).orElse(false);
    }

    /** Returns this mission with {@code more} appended to its warnings. */
    public Mission withWarnings(List<String> more) {
        List<String> all = new ArrayList<>(warnings);
        all.addAll(more);
        return new Mission(home, items, plannedSpeed, all);
    }

    /** Returns this mission with {@code item} appended as its last item. */
    public Mission withItem(MissionItem item) {
        List<MissionItem> all = new ArrayList<>(items);
        all.add(item);
        return new Mission(home, all, plannedSpeed, warnings);
    }
}
