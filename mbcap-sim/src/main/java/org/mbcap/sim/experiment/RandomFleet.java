package org.mbcap.sim.experiment;

import java.util.ArrayList;
import java.util.List;
import java.util.random.RandomGenerator;
import org.mbcap.geo.UtmPoint;

/**
 * Generates the random fleets of paper §5.4.1: start points and headings by Algorithm 1
 * (RanLoc) and Gauss-Markov missions by Algorithm 2 (RanMission), in the UTM plane around a
 * centre point.
 */
public final class RandomFleet {

    /** One UAV's start and mission: the start first, then the waypoints, all at altitude. */
    public record Route(UtmPoint start, double heading, List<UtmPoint> waypoints) {
        /** Copies the waypoints. */
        public Route {
            waypoints = List.copyOf(waypoints);
        }
    }

    private RandomFleet() {
    }

    /** Returns {@code spec.uavs()} routes around {@code centre}, drawn from {@code rng}. */
    public static List<Route> generate(RandomFleetSpec spec, UtmPoint centre,
            RandomGenerator rng) {
        double half = spec.areaSide() / 2;
        double minX = centre.x() - half;
        double minY = centre.y() - half;
        double[][] starts = randomLocations(spec, minX, minY, rng);
        List<Route> routes = new ArrayList<>(spec.uavs());
        for (double[] s : starts) {
            double heading = rng.nextDouble(0, 2 * Math.PI);
            routes.add(mission(spec, s[0], s[1], heading, minX, minY, rng));
        }
        return routes;
    }

    /**
     * Algorithm 1: random points, redrawn until every pair is at least minDistance apart.
     * A conflicting point is redrawn (lines 12-14) and the check starts over.
     */
    private static double[][] randomLocations(RandomFleetSpec spec, double minX, double minY,
            RandomGenerator rng) {
        int n = spec.uavs();
        double side = spec.areaSide();
        double[][] p = new double[n][];
        for (int i = 0; i < n; i++) {
            p[i] = new double[] {minX + rng.nextDouble() * side, minY + rng.nextDouble() * side};
        }
        double d2 = spec.minDistance() * spec.minDistance();
        boolean success = false;
        while (!success) {
            success = true;
            for (int i = 0; i < n && success; i++) {
                for (int j = i + 1; j < n && success; j++) {
                    double dx = p[i][0] - p[j][0];
                    double dy = p[i][1] - p[j][1];
                    if (dx * dx + dy * dy < d2) {
                        p[i] = new double[] {minX + rng.nextDouble() * side,
                            minY + rng.nextDouble() * side};
                        success = false;
                    }
                }
            }
        }
        return p;
    }

    /**
     * Algorithm 2 for one UAV: each segment turns by at most ±γ/2 with γ = 2π(1 − α) from the
     * previous heading; a point outside the area is redrawn with α = 0 (any heading) until it
     * falls inside, which makes the path bounce inward.
     */
    private static Route mission(RandomFleetSpec spec, double x0, double y0, double heading,
            double minX, double minY, RandomGenerator rng) {
        double z = spec.altitude();
        List<UtmPoint> wps = new ArrayList<>(spec.waypoints());
        UtmPoint start = new UtmPoint(x0, y0, z);
        wps.add(start);
        double px = x0;
        double py = y0;
        double prev = heading;
        double side = spec.areaSide();
        for (int j = 2; j <= spec.waypoints(); j++) {
            double gamma = 2 * Math.PI * (1 - spec.alpha());
            double d = rng.nextDouble(spec.segmentMin(), spec.segmentMax() + Math.ulp(
                    spec.segmentMax()));
            double b = prev + (rng.nextDouble() - 0.5) * gamma;
            double nx = px + d * Math.cos(b);
            double ny = py + d * Math.sin(b);
            while (!inside(nx, ny, minX, minY, side)) {
                gamma = 2 * Math.PI;
                b = prev + (rng.nextDouble() - 0.5) * gamma;
                nx = px + d * Math.cos(b);
                ny = py + d * Math.sin(b);
            }
            wps.add(new UtmPoint(nx, ny, z));
            px = nx;
            py = ny;
            prev = b;
        }
        return new Route(start, heading, wps);
    }

    private static boolean inside(double x, double y, double minX, double minY, double side) {
        return x >= minX && x <= minX + side && y >= minY && y <= minY + side;
    }
}
