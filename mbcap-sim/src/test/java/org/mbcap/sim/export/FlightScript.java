package org.mbcap.sim.export;

import java.util.ArrayList;
import java.util.List;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.UtmPoint;

/**
 * Synthesises a UAV's flight for the tests: a point mass that steers its velocity towards a
 * goal with bounded acceleration, sampled at 4 Hz like the simulator's telemetry, and the
 * protocol state each leg is flown in.
 */
final class FlightScript {

    static final double DT = 0.25;

    private final long id;
    private final double accel;
    private final List<TrackPoint> samples = new ArrayList<>();
    private final List<StateSpan> states = new ArrayList<>();
    private final List<UtmPoint> planned = new ArrayList<>();
    private double t;
    private double x;
    private double y;
    private double z;
    private double vx;
    private double vy;
    private double heading;
    private double climbRate;

    FlightScript(long id, UtmPoint start, double startTime, double accel) {
        this.id = id;
        this.accel = accel;
        this.t = startTime;
        this.x = start.x();
        this.y = start.y();
        this.z = start.z();
        sample();
    }

    /** Adds a mission waypoint (the planned path), without flying. */
    FlightScript plan(UtmPoint... waypoints) {
        planned.addAll(List.of(waypoints));
        return this;
    }

    /** Flies to {@code target} and stops there. */
    FlightScript goTo(UtmPoint target, double speed, ProtocolState state) {
        double from = t;
        int guard = 0;
        while ((Math.hypot(target.x() - x, target.y() - y) > 0.02 || Math.hypot(vx, vy) > 0.05)
                && guard++ < 100_000) {
            double dx = target.x() - x;
            double dy = target.y() - y;
            double d = Math.hypot(dx, dy);
            if (d < 0.3 && Math.hypot(vx, vy) < 0.6) {
                x = target.x();
                y = target.y();
                step(0, 0, target.z());
                vx = 0;
                vy = 0;
                break;
            }
            double v = Math.min(speed, Math.sqrt(2 * accel * 0.8 * d));
            step(d > 0 ? dx / d * v : 0, d > 0 ? dy / d * v : 0, target.z());
        }
        states.add(new StateSpan(from, t, state));
        return this;
    }

    /** Flies towards {@code target} without slowing, until within one step of it. */
    FlightScript passThrough(UtmPoint target, double speed, ProtocolState state) {
        double from = t;
        int guard = 0;
        while (Math.hypot(target.x() - x, target.y() - y) > speed * DT && guard++ < 100_000) {
            double dx = target.x() - x;
            double dy = target.y() - y;
            double d = Math.hypot(dx, dy);
            step(dx / d * speed, dy / d * speed, target.z());
        }
        states.add(new StateSpan(from, t, state));
        return this;
    }

    /** Flies towards {@code target} until {@code until} [s]; the next leg takes over. */
    FlightScript towardsUntil(UtmPoint target, double speed, double until,
            ProtocolState state) {
        double from = t;
        while (t < until - 1e-9) {
            double dx = target.x() - x;
            double dy = target.y() - y;
            double d = Math.hypot(dx, dy);
            double v = Math.min(speed, Math.sqrt(2 * accel * 0.8 * d));
            step(d > 0 ? dx / d * v : 0, d > 0 ? dy / d * v : 0, target.z());
        }
        states.add(new StateSpan(from, t, state));
        return this;
    }

    /** Brakes and hovers until {@code until} [s]. */
    FlightScript holdUntil(double until, ProtocolState state) {
        double from = t;
        while (t < until - 1e-9) {
            step(0, 0, z);
        }
        states.add(new StateSpan(from, t, state));
        return this;
    }

    /** Moves aside by (dx, dy) from wherever the UAV is and stops there. */
    FlightScript offset(double dx, double dy, double speed, ProtocolState state) {
        return goTo(new UtmPoint(x + dx, y + dy, z), speed, state);
    }

    /** Returns the current time [s]. */
    double now() {
        return t;
    }

    /** Returns the current position. */
    UtmPoint position() {
        return new UtmPoint(x, y, z);
    }

    UavTrack track(double plannedSpeed) {
        return new UavTrack(id, "UAV " + id, plannedSpeed, planned, samples, states);
    }

    private void step(double wantVx, double wantVy, double wantZ) {
        double ax = wantVx - vx;
        double ay = wantVy - vy;
        double a = Math.hypot(ax, ay);
        double max = accel * DT;
        if (a > max) {
            ax = ax / a * max;
            ay = ay / a * max;
        }
        vx += ax;
        vy += ay;
        if (Math.hypot(vx, vy) < 1e-3 && Math.hypot(wantVx, wantVy) == 0) {
            vx = 0;
            vy = 0;
        }
        x += vx * DT;
        y += vy * DT;
        double climb = Math.max(-2 * DT, Math.min(2 * DT, wantZ - z));
        z += climb;
        climbRate = climb / DT;
        t = Math.round((t + DT) * 1e6) / 1e6;
        sample();
    }

    private void sample() {
        double speed = Math.hypot(vx, vy);
        if (speed > 0.05) {
            heading = Math.atan2(vx, vy);
            if (heading < 0) {
                heading += 2 * Math.PI;
            }
        }
        samples.add(new TrackPoint(t, new UtmPoint(x, y, z), heading, speed, climbRate));
    }
}
