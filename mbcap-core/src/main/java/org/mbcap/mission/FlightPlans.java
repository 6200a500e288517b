package org.mbcap.mission;

import java.util.ArrayList;
import java.util.List;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;

/**
 * Builds the {@link FlightPlan} the protocol predicts along from a {@link Mission}: reference
 * §9.3 ("simplified mission"), with mission seq numbers as the autopilot numbers them (home 0,
 * the first item 1).
 *
 * <p>Every item with coordinates is kept; the take-off first. A final RTL becomes home at the
 * RTL altitude; a final LAND without coordinates makes the item before it the last point (the
 * UAV lands there). Altitudes become metres above the run's reference altitude: AMSL frames
 * minus the reference, relative frames plus the home's height above it (terrain frames are
 * taken as relative: there is no terrain model).
 */
public final class FlightPlans {

    private FlightPlans() {
    }

    /**
     * Returns the flight plan of {@code mission} in the plane of {@code projection}.
     *
     * @param referenceAltitude the run's reference altitude, AMSL [m]
     * @param rtlAltitude the altitude an RTL flies home at, above home [m] (ArduCopter RTL_ALT)
     */
    public static FlightPlan from(Mission mission, UtmProjection projection,
            double referenceAltitude, double rtlAltitude) {
        List<MissionItem> items = mission.items();
        GeoPoint home = mission.home().orElse(items.get(0).position());
        double homeAmsl = mission.home().map(GeoPoint::altitude).orElse(referenceAltitude);
        double homeAboveReference = homeAmsl - referenceAltitude;
        List<PlanWaypoint> points = new ArrayList<>();
        int finalSeq = items.size();
        for (int i = 0; i < items.size(); i++) {
            MissionItem item = items.get(i);
            int seq = i + 1;
            boolean last = i == items.size() - 1;
            switch (item.command()) {
                case RETURN_TO_LAUNCH -> {
                    UtmPoint h = projection.toUtm(home);
                    points.add(new PlanWaypoint(seq, h.withZ(homeAboveReference + rtlAltitude)));
                    finalSeq = seq - 1;
                }
                case LAND -> {
                    if (item.hasCoordinates()) {
                        points.add(new PlanWaypoint(seq, position(item, projection,
                                referenceAltitude, homeAboveReference)));
                    }
                    if (last) {
                        finalSeq = seq - 1;
                    }
                }
                default -> {
                    if (item.hasCoordinates() || item.command() == MissionCommand.TAKEOFF) {
                        GeoPoint at = item.hasCoordinates() ? item.position()
                                : new GeoPoint(home.latitudeDeg(), home.longitudeDeg(),
                                        item.position().altitude());
                        points.add(new PlanWaypoint(seq, position(
                                MissionItem.of(item.command(), item.frame(), at), projection,
                                referenceAltitude, homeAboveReference)));
                    }
                }
            }
        }
        if (points.isEmpty()) {
            throw new IllegalArgumentException("the mission has no item with coordinates");
        }
        return new FlightPlan(points, Math.max(finalSeq, points.get(0).seq()));
    }

    private static UtmPoint position(MissionItem item, UtmProjection projection,
            double referenceAltitude, double homeAboveReference) {
        UtmPoint p = projection.toUtm(item.position());
        double alt = item.position().altitude();
        double z = switch (item.frame()) {
            case GLOBAL, GLOBAL_INT -> alt - referenceAltitude;
            default -> alt + homeAboveReference;
        };
        return p.withZ(z);
    }
}
