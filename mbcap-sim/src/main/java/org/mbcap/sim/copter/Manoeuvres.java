package org.mbcap.sim.copter;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.mbcap.geo.UtmPoint;

/**
 * The manoeuvres the real ArduCopter SITLs were measured with (docs/copter-test/README.md),
 * flown on the virtual copter the same way and measured with the same definitions, on its
 * true state (the SITL's truth): no wind, no GPS error.
 */
final class Manoeuvres {

    /** The hover altitude every manoeuvre starts from [m]. */
    static final double ALTITUDE = 30;
    private static final double FAR = 12_000;
    private static final double STOP_SPEED = 0.3;

    private Manoeuvres() {
    }

    /** What one straight run from hover gave. */
    record Straight(double t90, double d90, double stopDistance, double stopTime) {
    }

    /** What one corner gave. */
    record Corner(double closest, double turnStart, double minSpeed) {
    }

    /** What the take-off gave. */
    record Takeoff(double to27m, double climbRate) {
    }

    /** What the LAND from 30 m gave. */
    record Landing(double rateHigh, double rateLow, double toTenMetres, double touchdown) {
    }

    /** What the GUIDED 20 m move gave. */
    record Sideways(double t50, double t90, double peakSpeed) {
    }

    /** A copter in the air: the clock the manoeuvre advances. */
    private static final class Flight {
        final VirtualCopter copter;
        final double dt;
        final long step;
        long now;

        Flight(VehicleProfile profile, CopterConfig config, CopterMission mission, double dt) {
            this.copter = new VirtualCopter(1, profile, config, mission, Wind.CALM,
                    GpsErrorModel.NONE, new SplittableRandom(1), 0);
            this.dt = dt;
            this.step = Math.round(dt * 1e9);
        }

        void step() {
            now += step;
            copter.advance(now, dt);
        }

        double seconds() {
            return now * 1e-9;
        }

        void run(double seconds) {
            long end = now + Math.round(seconds * 1e9);
            while (now < end) {
                step();
            }
        }

        UtmPoint at() {
            return copter.truePosition();
        }

        double speed() {
            return copter.trueGroundSpeed();
        }
    }

    /**
     * Takes off in GUIDED to {@link #ALTITUDE} and waits for a steady hover, as each measured
     * session did before its tests.
     */
    private static Flight hover(VehicleProfile profile, CopterConfig config,
            CopterMission mission, double dt) {
        Flight f = new Flight(profile, config, mission, dt);
        f.copter.setGroundMode(org.mbcap.copter.FlightMode.GUIDED);
        f.copter.arm();
        f.step();
        f.copter.takeoff(ALTITUDE);
        double settled = 0;
        while (settled < 2) {
            f.step();
            boolean still = f.speed() < 0.05 && Math.abs(f.copter.trueVerticalSpeed()) < 0.05
                    && Math.abs(f.at().z() - ALTITUDE) < 1.0;
            settled = still ? settled + dt : 0;
            if (f.seconds() > 120) {
                throw new IllegalStateException(profile + ": never hovered after take-off");
            }
        }
        return f;
    }

    /**
     * Flies from hover east on a 12 km leg at WPNAV_SPEED {@code speed} until steady, then
     * switches to BRAKE or LOITER: times to 90 % of WPNAV_SPEED from the AUTO command, and the
     * distance along the track and time from the stop command until the speed falls below
     * 0.3 m/s (§2/§3 of the measurement).
     */
    static Straight straight(VehicleProfile profile, CopterConfig base, double speed,
            boolean loiter, double dt) {
        UtmPoint home = new UtmPoint(0, 0, 0);
        CopterMission mission = CopterMission.simple(home, ALTITUDE,
                List.of(new UtmPoint(FAR, 0, ALTITUDE)), false);
        Flight f = hover(profile, base, mission, dt);
        f.copter.setParam("WPNAV_SPEED", speed * 100);
        double start = f.seconds();
        UtmPoint from = f.at();
        f.copter.startMission();
        double t90 = Double.NaN;
        double d90 = Double.NaN;
        double atSpeed = 0;
        int window = (int) Math.round(3 / dt);
        double[] recent = new double[window];
        int count = 0;
        double wpAccel = f.copter.config().wpAccel();
        while (true) {
            f.step();
            double t = f.seconds() - start;
            double v = f.speed();
            if (Double.isNaN(t90) && v >= 0.9 * speed) {
                t90 = t;
                d90 = f.at().x() - from.x();
            }
            atSpeed = v >= 0.99 * speed ? atSpeed + dt : 0;
            double old = recent[count % window];
            recent[count % window] = v;
            count++;
            boolean flat = count > window && t > speed / wpAccel + 5 && Math.abs(v - old) < 0.03;
            if (atSpeed >= 2 || flat || t > 90) {
                break;
            }
        }
        double vx = f.copter.trueGroundSpeed();
        UtmPoint at = f.at();
        double commanded = f.seconds();
        if (loiter) {
            f.copter.loiter();
        } else {
            f.copter.brake();
        }
        double prevT = 0;
        double prevV = vx;
        double prevD = 0;
        double stopDistance = Double.NaN;
        double stopTime = Double.NaN;
        while (f.seconds() - commanded < 40) {
            f.step();
            double t = f.seconds() - commanded;
            double v = f.speed();
            double d = f.at().x() - at.x();
            if (v < STOP_SPEED) {
                double w = (prevV - STOP_SPEED) / (prevV - v);
                stopDistance = prevD + w * (d - prevD);
                stopTime = prevT + w * (t - prevT);
                break;
            }
            prevT = t;
            prevV = v;
            prevD = d;
        }
        return new Straight(t90, d90, stopDistance, stopTime);
    }

    /** The legs' length at each corner speed (§4 of the measurement) [m]. */
    static double cornerLeg(double speed) {
        return speed <= 5 ? 150 : speed <= 10 ? 250 : 350;
    }

    /**
     * Flies the corner mission from hover at WPNAV_SPEED {@code speed}: four legs of equal
     * length on courses 090, 135, 225 and 000, so waypoints 1-3 are turns of 45, 90 and 135
     * deg; returns the three corners' figures in that order (§4 of the measurement).
     */
    static List<Corner> corners(VehicleProfile profile, CopterConfig base, double speed,
            double dt) {
        double leg = cornerLeg(speed);
        double[] courses = {90, 135, 225, 0};
        List<UtmPoint> points = new ArrayList<>();
        points.add(new UtmPoint(0, 0, ALTITUDE));
        for (double c : courses) {
            UtmPoint p = points.get(points.size() - 1);
            points.add(new UtmPoint(p.x() + leg * Math.sin(Math.toRadians(c)),
                    p.y() + leg * Math.cos(Math.toRadians(c)), ALTITUDE));
        }
        CopterMission mission = CopterMission.simple(new UtmPoint(0, 0, 0), ALTITUDE,
                points.subList(1, points.size()), false);
        Flight f = hover(profile, base, mission, dt);
        f.copter.setParam("WPNAV_SPEED", speed * 100);
        f.copter.startMission();
        List<double[]> path = new ArrayList<>();
        double limit = f.seconds() + 4 * leg / speed + 300;
        while (!f.copter.missionComplete() && f.seconds() < limit) {
            f.step();
            UtmPoint p = f.at();
            path.add(new double[] {p.x(), p.y(), f.speed()});
        }
        List<Corner> out = new ArrayList<>();
        for (int k = 1; k <= 3; k++) {
            out.add(corner(path, points, courses, k, leg));
        }
        return out;
    }

    /**
     * Measures corner {@code k} in the window from half-way along its incoming leg to half-way
     * along the outgoing one: the closest approach to the waypoint; the turn start, the
     * distance before the waypoint where the path last was within 0.5 m of the incoming line
     * before that closest approach; and the slowest speed.
     */
    private static Corner corner(List<double[]> path, List<UtmPoint> points, double[] courses,
            int k, double leg) {
        UtmPoint w = points.get(k);
        double inX = Math.sin(Math.toRadians(courses[k - 1]));
        double inY = Math.cos(Math.toRadians(courses[k - 1]));
        double outX = Math.sin(Math.toRadians(courses[k]));
        double outY = Math.cos(Math.toRadians(courses[k]));
        int from = k > 1 ? closestIndex(path, points.get(k - 1)) : 0;
        int to = closestIndex(path, points.get(k + 1));
        double closest = Double.MAX_VALUE;
        int closestAt = -1;
        double slowest = Double.MAX_VALUE;
        List<double[]> window = new ArrayList<>();
        for (int i = from; i < to; i++) {
            double rx = path.get(i)[0] - w.x();
            double ry = path.get(i)[1] - w.y();
            double alongIn = rx * inX + ry * inY;
            double alongOut = rx * outX + ry * outY;
            if (alongIn < -leg / 2 || alongOut > leg / 2) {
                continue;
            }
            double cross = -rx * inY + ry * inX;
            double dist = Math.hypot(rx, ry);
            window.add(new double[] {-alongIn, cross});
            if (dist < closest) {
                closest = dist;
                closestAt = window.size() - 1;
            }
            slowest = Math.min(slowest, path.get(i)[2]);
        }
        int j = closestAt;
        while (j > 0 && Math.abs(window.get(j)[1]) > 0.5) {
            j--;
        }
        return new Corner(closest, window.get(j)[0], slowest);
    }

    private static int closestIndex(List<double[]> path, UtmPoint p) {
        int best = 0;
        double d = Double.MAX_VALUE;
        for (int i = 0; i < path.size(); i++) {
            double e = Math.hypot(path.get(i)[0] - p.x(), path.get(i)[1] - p.y());
            if (e < d) {
                d = e;
                best = i;
            }
        }
        return best;
    }

    /**
     * Arms in GUIDED and sends the take-off to 30 m {@code commandDelay} s after the arm took
     * effect (the measured gap between the arm ACK and the take-off command): the time from
     * arming to 27 m, and the mean climb rate between 5 and 25 m (§5).
     */
    static Takeoff takeoff(VehicleProfile profile, CopterConfig base, double commandDelay,
            double dt) {
        UtmPoint home = new UtmPoint(0, 0, 0);
        CopterMission mission = new CopterMission(home, List.of());
        Flight f = new Flight(profile, base, mission, dt);
        f.copter.setGroundMode(org.mbcap.copter.FlightMode.GUIDED);
        f.copter.arm();
        while (!f.copter.armed()) {
            f.step();
        }
        double armed = f.seconds();
        f.run(commandDelay);
        f.copter.takeoff(ALTITUDE);
        double t5 = Double.NaN;
        double t25 = Double.NaN;
        double t27 = Double.NaN;
        while (Double.isNaN(t27) && f.seconds() - armed < 120) {
            f.step();
            double z = f.at().z();
            double t = f.seconds() - armed;
            if (Double.isNaN(t5) && z >= 5) {
                t5 = t;
            }
            if (Double.isNaN(t25) && z >= 25) {
                t25 = t;
            }
            if (z >= 0.9 * ALTITUDE) {
                t27 = t;
            }
        }
        return new Takeoff(t27, 20 / (t25 - t5));
    }

    /**
     * Lands in LAND from a 30 m hover: the descent rates between 25 and 15 m and between 8 and
     * 2 m, and the times from the command to 10 m and to touch-down (altitude under 0.5 m and
     * sinking slower than 0.15 m/s) (§5).
     */
    static Landing landing(VehicleProfile profile, CopterConfig base, double dt) {
        UtmPoint home = new UtmPoint(0, 0, 0);
        CopterMission mission = new CopterMission(home, List.of());
        Flight f = hover(profile, base, mission, dt);
        double start = f.seconds();
        f.copter.land();
        double[] at = {Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN};
        double[] levels = {25, 15, 8, 2, 10};
        double touchdown = Double.NaN;
        while (Double.isNaN(touchdown) && f.seconds() - start < 200) {
            f.step();
            double z = f.at().z();
            double t = f.seconds() - start;
            for (int i = 0; i < levels.length; i++) {
                if (Double.isNaN(at[i]) && z <= levels[i]) {
                    at[i] = t;
                }
            }
            if (z < 0.5 && f.copter.trueVerticalSpeed() > -0.15) {
                touchdown = t;
            }
        }
        return new Landing(10 / (at[1] - at[0]), 6 / (at[3] - at[2]), at[4], touchdown);
    }

    /** Moves 20 m north from a hover with a GUIDED position target (§6). */
    static Sideways sideways(VehicleProfile profile, CopterConfig base, double dt) {
        UtmPoint home = new UtmPoint(0, 0, 0);
        CopterMission mission = new CopterMission(home, List.of());
        Flight f = hover(profile, base, mission, dt);
        UtmPoint from = f.at();
        double start = f.seconds();
        f.copter.goTo(new UtmPoint(from.x(), from.y() + 20, from.z()));
        double t50 = Double.NaN;
        double t90 = Double.NaN;
        double peak = 0;
        while (f.seconds() - start < 30) {
            f.step();
            double moved = f.at().y() - from.y();
            double t = f.seconds() - start;
            peak = Math.max(peak, f.speed());
            if (Double.isNaN(t50) && moved >= 10) {
                t50 = t;
            }
            if (Double.isNaN(t90) && moved >= 18) {
                t90 = t;
            }
        }
        return new Sideways(t50, t90, peak);
    }
}
