package org.mbcap.protocol;

import java.util.ArrayList;
import java.util.List;
import java.util.OptionalDouble;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.UtmPoint;
import org.mbcap.mission.FlightPlan;
import org.mbcap.mission.PlanWaypoint;

/** Small builders shared by the protocol tests. */
final class Fixtures {

    static final long SECOND = 1_000_000_000L;
    static final double X0 = 725_000;
    static final double Y0 = 4_372_000;

    private Fixtures() {
    }

    /** A point relative to (X0, Y0), at altitude z. */
    static UtmPoint at(double dx, double dy, double z) {
        return new UtmPoint(X0 + dx, Y0 + dy, z);
    }

    static UtmPoint at(double dx, double dy) {
        return at(dx, dy, 30);
    }

    /** A flight plan through {@code points}: take-off seq 1, then 2, 3, ... */
    static FlightPlan plan(UtmPoint... points) {
        List<PlanWaypoint> wps = new ArrayList<>();
        for (int i = 0; i < points.length; i++) {
            wps.add(new PlanWaypoint(i + 1, points[i]));
        }
        return new FlightPlan(wps, points.length);
    }

    static Telemetry telemetry(long t, UtmPoint p, double speed, int lastReached) {
        return new Telemetry(t, p, speed, 0, 0, FlightMode.AUTO, true, lastReached,
                OptionalDouble.empty());
    }

    /** Motion at {@code p}, speed {@code v}, acceleration {@code a}, with the given history. */
    static MotionState motion(long t, UtmPoint p, double v, double a, int lastReached,
            UtmPoint... history) {
        List<UtmPoint> recent = new ArrayList<>(List.of(history));
        recent.add(p);
        return new MotionState(telemetry(t, p, v, lastReached), a, recent);
    }
}
