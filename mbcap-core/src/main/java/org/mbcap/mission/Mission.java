package org.mbcap.mission;

import java.util.List;
import java.util.Objects;
import java.util.Optional;
import org.mbcap.geo.GeoPoint;

/**
 * Holds a mission as read from a file: the planned home, the items without home, and the planned
 * speed if the file states one.
 *
 * <p>The record checks only its structure. The rules on which command may come where (reference
 * §9.1) are checked by the readers, which can name the file and line that breaks them.
 *
 * @param home the home position of the file (QGC WPL seq 0, {@code .plan} plannedHomePosition);
 *     empty for KML, which has none
 * @param items the mission items in order, home excluded; never empty
 * @param plannedSpeed the planned ground speed [m/s] ({@code .plan} cruiseSpeed), if any; the
 *     beacon carries it as pspeed (paper §4.3)
 */
public record Mission(Optional<GeoPoint> home, List<MissionItem> items,
        Optional<Double> plannedSpeed) {

    /** Copies the items and checks that there is at least one and the speed is positive. */
    public Mission {
        Objects.requireNonNull(home, "home");
        Objects.requireNonNull(plannedSpeed, "plannedSpeed");
        items = List.copyOf(items);
        if (items.isEmpty()) {
            throw new IllegalArgumentException("a mission needs at least one item");
        }
        plannedSpeed.ifPresent(speed -> {
            if (!(speed > 0 && Double.isFinite(speed))) {
                throw new IllegalArgumentException("planned speed must be > 0 m/s: " + speed);
            }
        });
    }

    /** Creates a mission without home and without planned speed, as KML gives. */
    public Mission(List<MissionItem> items) {
        this(Optional.empty(), items, Optional.empty());
    }
}
