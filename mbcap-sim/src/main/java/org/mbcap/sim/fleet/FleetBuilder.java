package org.mbcap.sim.fleet;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.mission.FlightPlan;
import org.mbcap.mission.FlightPlans;
import org.mbcap.mission.Mission;
import org.mbcap.mission.MissionCommand;
import org.mbcap.mission.MissionItem;
import org.mbcap.mission.PlanWaypoint;
import org.mbcap.sim.copter.CopterMission;
import org.mbcap.sim.engine.RandomStreams;
import org.mbcap.sim.scenario.RandomFleetSpec;
import org.mbcap.sim.scenario.Scenario;
import org.mbcap.sim.scenario.UavSpec;
import org.mbcap.sim.world.UavSetup;

/**
 * Turns a scenario's UAVs (listed, or a random fleet drawn from the run seed) into {@link
 * UavSetup}s in the run's UTM plane. The zone and the reference altitude come from the
 * scenario's origin (ARCHITECTURE.md, "Geography").
 */
public final class FleetBuilder {

    /** The altitude an RTL flies home at [m] (ArduCopter's RTL_ALT default, 15 m). */
    public static final double RTL_ALTITUDE = 15.0;

    private FleetBuilder() {
    }

    /** Returns the projection of the run of {@code scenario}. */
    public static UtmProjection projection(Scenario scenario) {
        return UtmProjection.forHome(scenario.origin());
    }

    /** Returns the UAVs of {@code scenario}, ready to fly, in order of id. */
    public static List<UavSetup> build(Scenario scenario) {
        UtmProjection projection = projection(scenario);
        double reference = scenario.origin().altitude();
        List<UavSetup> out = new ArrayList<>();
        if (scenario.randomFleet().isPresent()) {
            RandomFleetSpec spec = scenario.randomFleet().get();
            UtmPoint centre = projection.toUtm(scenario.origin()).withZ(0);
            List<RandomFleet.Route> routes = RandomFleet.generate(spec, centre,
                    new RandomStreams(scenario.seed()).stream("fleet"));
            for (int i = 0; i < routes.size(); i++) {
                out.add(fromRoute(i + 1, spec.speed(), routes.get(i)));
            }
        } else {
            for (UavSpec u : scenario.uavs()) {
                out.add(fromMission(u, projection, reference));
            }
        }
        out.sort((a, b) -> Long.compare(a.id(), b.id()));
        return out;
    }

    /** A random route: take off at its start, fly its waypoints, land at the last one. */
    static UavSetup fromRoute(long id, double speed, RandomFleet.Route route) {
        List<UtmPoint> wps = route.waypoints();
        UtmPoint start = wps.get(0);
        CopterMission cm = CopterMission.simple(start.withZ(0), start.z(), wps.subList(1,
                wps.size()), true);
        List<PlanWaypoint> plan = new ArrayList<>();
        for (int k = 0; k < wps.size(); k++) {
            plan.add(new PlanWaypoint(k + 1, wps.get(k)));
        }
        List<UtmPoint> path = new ArrayList<>();
        path.add(start.withZ(0));
        path.addAll(wps);
        return new UavSetup(id, speed, 0, cm, new FlightPlan(plan, wps.size()), path);
    }

    /**
     * A mission from a file or inline waypoints, flown where ArduCopter flies each item
     * (FlightPlans says where): the take-off at home, lat/lon 0 and altitude 0 where the copter
     * is, a LAND with coordinates at the altitude it is at; items that move nothing are left
     * out by {@link CopterMission#fromItems}.
     */
    static UavSetup fromMission(UavSpec u, UtmProjection projection, double reference) {
        Mission m = u.mission();
        GeoPoint homeGeo = m.home().orElse(m.items().get(0).position());
        double homeAboveReference = m.home().map(GeoPoint::altitude).orElse(reference)
                - reference;
        UtmPoint home = projection.toUtm(homeGeo).withZ(homeAboveReference);
        FlightPlan plan = FlightPlans.from(m, projection, reference, RTL_ALTITUDE,
                u.guidedTakeoff());
        List<CopterMission.Item> items = new ArrayList<>();
        List<MissionItem> mi = m.items();
        UtmPoint at = u.guidedTakeoff().isPresent()
                ? home.withZ(homeAboveReference + u.guidedTakeoff().getAsDouble()) : home;
        for (int i = 0; i < mi.size(); i++) {
            MissionItem item = mi.get(i);
            MissionCommand command = item.command();
            Optional<UtmPoint> position = Optional.empty();
            if (command == MissionCommand.TAKEOFF) {
                position = Optional.of(home.withZ(homeAboveReference
                        + item.position().altitude()));
            } else if (command.fliesToPosition()) {
                UtmPoint xy = item.hasCoordinates() ? projection.toUtm(item.position()) : at;
                double alt = item.position().altitude();
                double z = alt == 0 ? at.z() : switch (item.frame()) {
                    case GLOBAL, GLOBAL_INT -> alt - reference;
                    default -> alt + homeAboveReference;
                };
                position = Optional.of(xy.withZ(z));
            } else if (command == MissionCommand.LAND && item.hasCoordinates()) {
                position = Optional.of(projection.toUtm(item.position()).withZ(at.z()));
            }
            if (position.isPresent()) {
                at = position.get();
            } else if (command == MissionCommand.RETURN_TO_LAUNCH) {
                at = home;
            }
            items.add(new CopterMission.Item(i + 1, command.id(), item.param1(), item.param2(),
                    item.param3(), position));
        }
        CopterMission cm = CopterMission.fromItems(home, items);
        List<UtmPoint> path = new ArrayList<>();
        path.add(home);
        plan.waypoints().forEach(w -> path.add(w.point()));
        return new UavSetup(u.id(), u.speed(), u.startDelay(), cm, plan, path,
                u.guidedTakeoff());
    }
}
