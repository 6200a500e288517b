package org.mbcap.uav;

import java.util.List;
import java.util.Locale;
import java.util.Optional;
import org.mbcap.geo.GeoPoint;
import org.mbcap.mission.Mission;
import org.mbcap.mission.MissionCommand;
import org.mbcap.mission.MissionFrame;
import org.mbcap.mission.MissionItem;

/**
 * What a mission must be for the jar to upload it (issue 23, item 10: a waypoint 17 000 km
 * from home, one at -50 m and one at 0,0 were uploaded without a word, and a mission of more
 * than 65 535 items was silently cut to fit MAVLink's 16-bit count). Each check gives one line
 * naming the item (its number in the file, from 1).
 */
final class MissionChecks {

    /** MAVLink's MISSION_COUNT is 16 bits, and item 0 is the autopilot's home. */
    static final int MAX_ITEMS = 65_534;
    /**
     * How far from home a positioned item may lie [m]: far above any multicopter's range, far
     * below a typing error of degrees.
     */
    static final double MAX_DISTANCE_FROM_HOME = 20_000;

    private MissionChecks() {
    }

    /** Checks what needs no home: the item count, waypoints at 0,0, heights below ground. */
    static Optional<String> check(Mission mission) {
        List<MissionItem> items = mission.items();
        if (items.size() > MAX_ITEMS) {
            return Optional.of(items.size() + " items, more than the " + MAX_ITEMS
                    + " MAVLink can upload (nothing is cut off: split the mission)");
        }
        for (int i = 0; i < items.size(); i++) {
            MissionItem item = items.get(i);
            boolean waypoint = item.command() == MissionCommand.WAYPOINT
                    || item.command() == MissionCommand.SPLINE_WAYPOINT;
            if (waypoint && !item.hasCoordinates()) {
                return Optional.of("item " + (i + 1) + ": a waypoint at latitude 0, longitude "
                        + "0 (no position): give its coordinates");
            }
            if (item.hasCoordinates() && relative(item.frame())
                    && item.position().altitude() < 0) {
                return Optional.of(String.format(Locale.ROOT, "item %d: %.1f m, below the "
                        + "ground (its altitude is relative to home or terrain)", i + 1,
                        item.position().altitude()));
            }
        }
        return Optional.empty();
    }

    /**
     * Checks the mission against the home it is flown from: every positioned item within
     * {@link #MAX_DISTANCE_FROM_HOME}, and no item given above sea level below home.
     */
    static Optional<String> check(Mission mission, GeoPoint home) {
        List<MissionItem> items = mission.items();
        for (int i = 0; i < items.size(); i++) {
            MissionItem item = items.get(i);
            if (!item.hasCoordinates()) {
                continue;
            }
            double d = PreflightCheck.distance(home, item.position());
            if (d > MAX_DISTANCE_FROM_HOME) {
                return Optional.of(String.format(Locale.ROOT, "item %d lies %.1f km from the "
                        + "home %.6f,%.6f, more than %.0f km: is it this UAV's mission?", i + 1,
                        d / 1000, home.latitudeDeg(), home.longitudeDeg(),
                        MAX_DISTANCE_FROM_HOME / 1000));
            }
            if (!relative(item.frame()) && item.position().altitude() < home.altitude()) {
                return Optional.of(String.format(Locale.ROOT, "item %d: %.1f m above sea "
                        + "level, below the home's %.1f m", i + 1, item.position().altitude(),
                        home.altitude()));
            }
        }
        return Optional.empty();
    }

    private static boolean relative(MissionFrame frame) {
        return frame != MissionFrame.GLOBAL && frame != MissionFrame.GLOBAL_INT
                && frame != MissionFrame.MISSION;
    }
}
