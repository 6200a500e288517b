package org.mbcap.sim.fleet;

import java.util.ArrayList;
import java.util.List;
import java.util.random.RandomGenerator;
import org.mbcap.geo.UtmPoint;
import org.mbcap.sim.scenario.RandomFleetSpec;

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
     * Algorithm 1: random points, each redrawn while it lies closer than minDistance to
     * another. The paper's loop restarts its pairwise scan after every redraw, which is
     * O(n^3); here each point is drawn in turn and checked against the ones before it through
     * a grid of minDistance cells, which accepts the same configurations (every pair at least
     * minDistance apart, each point uniform over what remains) in about O(n).
     */
    private static double[][] randomLocations(RandomFleetSpec spec, double minX, double minY,
            RandomGenerator rng) {
        int n = spec.uavs();
        double side = spec.areaSide();
        double d = spec.minDistance();
        double[][] p = new double[n][];
        if (d <= 0) {
            for (int i = 0; i < n; i++) {
                p[i] = new double[] {minX + rng.nextDouble() * side,
                    minY + rng.nextDouble() * side};
            }
            return p;
        }
        int cells = (int) Math.ceil(side / d) + 1;
        List<List<Integer>> grid = new ArrayList<>(cells * cells);
        for (int c = 0; c < cells * cells; c++) {
            grid.add(null);
        }
        double d2 = d * d;
        for (int i = 0; i < n; i++) {
            while (true) {
                double x = minX + rng.nextDouble() * side;
                double y = minY + rng.nextDouble() * side;
                int cx = (int) ((x - minX) / d);
                int cy = (int) ((y - minY) / d);
                if (clear(p, grid, cells, cx, cy, x, y, d2)) {
                    p[i] = new double[] {x, y};
                    int c = cy * cells + cx;
                    if (grid.get(c) == null) {
                        grid.set(c, new ArrayList<>(2));
                    }
                    grid.get(c).add(i);
                    break;
                }
            }
        }
        return p;
    }

    private static boolean clear(double[][] p, List<List<Integer>> grid, int cells, int cx,
            int cy, double x, double y, double d2) {
        for (int gx = Math.max(0, cx - 1); gx <= Math.min(cells - 1, cx + 1); gx++) {
            for (int gy = Math.max(0, cy - 1); gy <= Math.min(cells - 1, cy + 1); gy++) {
                List<Integer> members = grid.get(gy * cells + gx);
                if (members == null) {
                    continue;
                }
                for (int j : members) {
                    double dx = p[j][0] - x;
                    double dy = p[j][1] - y;
                    if (dx * dx + dy * dy < d2) {
                        return false;
                    }
                }
            }
        }
        return true;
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
