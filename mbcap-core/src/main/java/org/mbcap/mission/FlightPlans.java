package org.mbcap.mission;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.OptionalDouble;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;

/**
 * Builds the {@link FlightPlan} the protocol predicts along from a {@link Mission}: reference
 * §9.3 ("simplified mission"), with mission seq numbers as the autopilot numbers them (home 0,
 * the first item 1), and the points where ArduCopter flies each navigation item
 * (ArduCopter/mode_auto.cpp).
 *
 * <p>The take-off climbs where the copter stands, at home. A waypoint or loiter is its point;
 * latitude and longitude 0 mean where the copter is, altitude 0 the altitude it is at
 * ({@code ModeAuto::loc_from_cmd}). LOITER_TURNS is the circle it flies: the point where it
 * meets the circle, then eight points a turn around it. A LAND with coordinates flies there at
 * the altitude it is at ({@code shift_alt_to_current_alt}); a final RTL becomes home at the RTL
 * altitude. NAV_DELAY and the items that do not move the copter add no point. Altitudes become
 * metres above the run's reference altitude: AMSL frames minus the reference, relative frames
 * plus the home's height above it (terrain frames are taken as relative: there is no terrain
 * model).
 */
public final class FlightPlans {

    /** ArduCopter's CIRCLE_RADIUS default, flown by a LOITER_TURNS of radius 0 [m]. */
    public static final double DEFAULT_CIRCLE_RADIUS = 10.0;
    /** Points a turn of a LOITER_TURNS circle in the plan. */
    private static final int POINTS_PER_TURN = 8;
    /** Two plan points closer than this are one [m]. */
    private static final double SAME_POINT = 1e-6;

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
        return from(mission, projection, referenceAltitude, rtlAltitude, OptionalDouble.empty());
    }

    /**
     * Returns the flight plan of {@code mission}; a mission without a take-off item that is
     * flown after a GUIDED take-off to {@code guidedTakeoff} metres above home starts with that
     * climb, as seq 0 (the copter reports no item reached before AUTO).
     *
     * @param guidedTakeoff the GUIDED take-off altitude above home [m], if the copter is flown
     *     up before AUTO
     */
    public static FlightPlan from(Mission mission, UtmProjection projection,
            double referenceAltitude, double rtlAltitude, OptionalDouble guidedTakeoff) {
        List<MissionItem> items = mission.items();
        GeoPoint homeGeo = mission.home().orElse(items.get(0).position());
        double homeAmsl = mission.home().map(GeoPoint::altitude).orElse(referenceAltitude);
        double homeAboveReference = homeAmsl - referenceAltitude;
        UtmPoint home = projection.toUtm(homeGeo).withZ(homeAboveReference);
        Builder plan = new Builder();
        if (guidedTakeoff.isPresent() && !mission.startsWithTakeoff()) {
            plan.add(0, home.withZ(homeAboveReference + guidedTakeoff.getAsDouble()));
        }
        UtmPoint at = plan.last().orElse(home);
        MissionItem lastNavigation = mission.lastNavigation().orElseThrow();
        int finalSeq = 0;
        for (int i = 0; i < items.size(); i++) {
            MissionItem item = items.get(i);
            int seq = i + 1;
            MissionCommand command = item.command();
            if (!command.isNavigation()) {
                continue;
            }
            boolean last = item == lastNavigation;
            switch (command) {
                case TAKEOFF -> at = plan.add(seq, home.withZ(homeAboveReference
                        + item.position().altitude()));
                case RETURN_TO_LAUNCH -> at = plan.add(seq, home.withZ(homeAboveReference
                        + rtlAltitude));
                case LAND -> {
                    if (item.hasCoordinates()) {
                        at = plan.add(seq, projection.toUtm(item.position()).withZ(at.z()));
                    }
                }
                case LOITER_TURNS -> at = circle(plan, seq, item,
                        target(item, at, projection, referenceAltitude, homeAboveReference), at);
                case DELAY -> {
                    // Holds where it is.
                }
                default -> at = plan.add(seq, target(item, at, projection, referenceAltitude,
                        homeAboveReference));
            }
            if (!last || !(command == MissionCommand.LAND
                    || command == MissionCommand.RETURN_TO_LAUNCH)) {
                finalSeq = seq;
            }
        }
        if (plan.points.isEmpty()) {
            throw new IllegalArgumentException("the mission has no item with coordinates");
        }
        return new FlightPlan(plan.points, Math.max(finalSeq, plan.points.get(0).seq()));
    }

    /**
     * Returns where a waypoint or loiter flies to: its own position, with the copter's for a
     * latitude and longitude of 0 and its altitude for an altitude of 0 (loc_from_cmd).
     */
    private static UtmPoint target(MissionItem item, UtmPoint at, UtmProjection projection,
            double referenceAltitude, double homeAboveReference) {
        UtmPoint xy = item.hasCoordinates() ? projection.toUtm(item.position()) : at;
        double alt = item.position().altitude();
        double z;
        if (alt == 0) {
            z = at.z();
        } else {
            z = switch (item.frame()) {
                case GLOBAL, GLOBAL_INT -> alt - referenceAltitude;
                default -> alt + homeAboveReference;
            };
        }
        return xy.withZ(z);
    }

    /**
     * Adds the circle of a LOITER_TURNS around {@code centre}: the point nearest {@code from}
     * on it (where ArduCopter starts circling, {@code get_closest_point_on_circle}), then eight
     * points a turn, clockwise unless the radius (param3) is negative, for param1 turns.
     *
     * @return where the circle ends
     */
    private static UtmPoint circle(Builder plan, int seq, MissionItem item, UtmPoint centre,
            UtmPoint from) {
        double radius = Math.abs(item.param3()) == 0 ? DEFAULT_CIRCLE_RADIUS
                : Math.abs(item.param3());
        double direction = item.param3() < 0 ? 1 : -1;  // counter-clockwise: angle grows
        double dx = from.x() - centre.x();
        double dy = from.y() - centre.y();
        // At the centre ArduCopter starts behind the vehicle: south of a north-facing copter.
        double start = Math.hypot(dx, dy) < SAME_POINT ? -Math.PI / 2 : Math.atan2(dy, dx);
        int steps = (int) Math.ceil(item.param1() * POINTS_PER_TURN);
        UtmPoint end = plan.add(seq, onCircle(centre, radius, start));
        for (int k = 1; k <= steps; k++) {
            double turned = Math.min(k, item.param1() * POINTS_PER_TURN) / POINTS_PER_TURN;
            end = plan.add(seq, onCircle(centre, radius, start + direction * 2 * Math.PI
                    * turned));
        }
        return end;
    }

    private static UtmPoint onCircle(UtmPoint centre, double radius, double angle) {
        return new UtmPoint(centre.x() + radius * Math.cos(angle),
                centre.y() + radius * Math.sin(angle), centre.z());
    }

    /** Collects the plan's points, leaving out a point equal to the one before it. */
    private static final class Builder {
        private final List<PlanWaypoint> points = new ArrayList<>();

        UtmPoint add(int seq, UtmPoint point) {
            Optional<UtmPoint> previous = last();
            if (previous.isEmpty() || previous.get().distance3d(point) > SAME_POINT) {
                points.add(new PlanWaypoint(seq, point));
            }
            return point;
        }

        Optional<UtmPoint> last() {
            return points.isEmpty() ? Optional.empty()
                    : Optional.of(points.get(points.size() - 1).point());
        }
    }
}
