package org.mbcap.uav;

import java.util.Locale;
import java.util.Optional;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.GeoPoint;
import org.mbcap.mission.Mission;
import org.mbcap.mission.MissionItem;
import org.mbcap.uav.mavlink.MavlinkCopter;

/**
 * What must hold before a deployment touches the flight controller's mission or flies: the
 * same checks for {@code --autostart} and for the companion's {@code setup} (issue 17 §5).
 * Today's failures it prevents: a Valencia mission uploaded to a copter whose home was on
 * another continent, and a copter already flying its mission in AUTO switched to GUIDED, told
 * to take off and sent a disarm in flight.
 *
 * <ul>
 * <li>the flight controller gives telemetry;</li>
 * <li>the copter is not armed, and not in the air (1 m above home or more, or climbing or
 *     sinking faster than 0.5 m/s): never overridden, since the jar's steps assume a copter on
 *     the ground and would otherwise command a flying one;</li>
 * <li>the mission's first position lies within {@code maxHomeDistance} of the flight
 *     controller's home (1 km by default): a wrong mission or a wrong home; {@code --force}
 *     overrides this one.</li>
 * </ul>
 */
public final class PreflightCheck {

    /** The default largest distance from home to the mission's first position [m]. */
    public static final double MAX_HOME_DISTANCE = 1000;
    private static final double EARTH_RADIUS = 6_371_008.8;

    private PreflightCheck() {
    }

    /**
     * Returns why the copter must not be armed, taken off or given a mission, or empty:
     * no telemetry, armed, or in the air.
     */
    public static Optional<String> onTheGround(MavlinkCopter copter) {
        Optional<Telemetry> t = copter.telemetry();
        if (t.isEmpty()) {
            return Optional.of("no telemetry from the flight controller");
        }
        if (copter.armed() || t.get().armed()) {
            return Optional.of("the copter is armed already (mode " + copter.mode()
                    + "): land and disarm it first");
        }
        double z = t.get().position().z();
        if (z >= FlightSteps.ON_GROUND_BELOW || Math.abs(t.get().verticalSpeed()) >= 0.5) {
            return Optional.of(String.format(Locale.ROOT, "the copter is in the air (%.1f m "
                    + "above home, %.1f m/s vertical): land it first", z,
                    t.get().verticalSpeed()));
        }
        return Optional.empty();
    }

    /**
     * Returns why {@code mission} does not belong to a copter whose home is {@code home}, or
     * empty: its first position is farther than {@code maxDistance} [m] from home.
     */
    public static Optional<String> nearHome(Mission mission, GeoPoint home,
            double maxDistance) {
        Optional<GeoPoint> first = mission.items().stream().filter(MissionItem::hasCoordinates)
                .map(MissionItem::position).findFirst();
        if (first.isEmpty()) {
            return Optional.empty();
        }
        double d = distance(home, first.get());
        if (d <= maxDistance) {
            return Optional.empty();
        }
        return Optional.of(String.format(Locale.ROOT, "the mission's first waypoint (%.6f, "
                + "%.6f) is %s from the flight controller's home (%.6f, %.6f), more than the "
                + "%.0f m allowed (maxHomeDistance in uav.json): a wrong mission or a wrong "
                + "home? (--force flies it anyway)", first.get().latitudeDeg(),
                first.get().longitudeDeg(), describe(d), home.latitudeDeg(),
                home.longitudeDeg(), maxDistance));
    }

    /** Returns the great-circle distance between {@code a} and {@code b} [m]. */
    static double distance(GeoPoint a, GeoPoint b) {
        double p1 = Math.toRadians(a.latitudeDeg());
        double p2 = Math.toRadians(b.latitudeDeg());
        double dp = p2 - p1;
        double dl = Math.toRadians(b.longitudeDeg() - a.longitudeDeg());
        double h = Math.sin(dp / 2) * Math.sin(dp / 2)
                + Math.cos(p1) * Math.cos(p2) * Math.sin(dl / 2) * Math.sin(dl / 2);
        return 2 * EARTH_RADIUS * Math.asin(Math.min(1, Math.sqrt(h)));
    }

    private static String describe(double metres) {
        return metres >= 10_000 ? String.format(Locale.ROOT, "%.0f km", metres / 1000)
                : String.format(Locale.ROOT, "%.0f m", metres);
    }
}
