package org.mbcap.sim.copter;

import java.util.List;
import java.util.SplittableRandom;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import org.mbcap.geo.UtmPoint;

/** Drives a {@link VirtualCopter} through time for tests, as the engine would. */
final class Flight {

    static final UtmPoint HOME = new UtmPoint(0, 0, 0);
    static final double ALTITUDE = 20;

    final VirtualCopter copter;
    final double dt;
    private final long step;
    long now;

    Flight(VirtualCopter copter, double dt) {
        this.copter = copter;
        this.dt = dt;
        this.step = Math.round(dt * 1e9);
    }

    /** Returns a copter with no GPS error, seed 1, starting at time 0. */
    static VirtualCopter copter(CopterConfig config, CopterMission mission, Wind wind) {
        return new VirtualCopter(7, config, mission, wind, GpsErrorModel.NONE,
                new SplittableRandom(1), 0);
    }

    /** Returns a copter of {@code profile} with its defaults, no GPS error, seed 1. */
    static VirtualCopter copter(VehicleProfile profile, CopterConfig config,
            CopterMission mission, Wind wind) {
        return new VirtualCopter(7, profile, config, mission, wind, GpsErrorModel.NONE,
                new SplittableRandom(1), 0);
    }

    /**
     * Returns a flight of a {@code profile} copter with its defaults but WPNAV_SPEED {@code
     * speed} over {@code waypoints} at 20 m, landing at the end.
     */
    static Flight over(VehicleProfile profile, double speed, Wind wind, double dt,
            UtmPoint... waypoints) {
        CopterMission m = CopterMission.simple(HOME, ALTITUDE, List.of(waypoints), true);
        return new Flight(copter(profile, profile.defaults().withWpSpeed(speed), m, wind), dt);
    }

    /** Returns a flight of a default copter over {@code waypoints} at 20 m, landing at the end. */
    static Flight over(CopterConfig config, Wind wind, double dt, UtmPoint... waypoints) {
        CopterMission m = CopterMission.simple(HOME, ALTITUDE, List.of(waypoints), true);
        return new Flight(copter(config, m, wind), dt);
    }

    /** Returns a level point at the mission altitude. */
    static UtmPoint at(double x, double y) {
        return new UtmPoint(x, y, ALTITUDE);
    }

    /** Arms, starts the mission and flies until the take-off is reached. */
    Flight takeOff() {
        copter.arm();
        copter.startMission();
        runUntil(() -> copter.lastReachedSeq() >= 1, 60);
        return this;
    }

    /** Advances one physics step. */
    void step() {
        now += step;
        copter.advance(now, dt);
    }

    /** Advances {@code seconds} of simulated time. */
    void run(double seconds) {
        long end = now + Math.round(seconds * 1e9);
        while (now < end) {
            step();
        }
    }

    /** Advances {@code seconds}, handing the copter to {@code each} after every step. */
    void run(double seconds, Consumer<VirtualCopter> each) {
        long end = now + Math.round(seconds * 1e9);
        while (now < end) {
            step();
            each.accept(copter);
        }
    }

    /** Advances until {@code condition} holds; fails the test after {@code maxSeconds}. */
    void runUntil(BooleanSupplier condition, double maxSeconds) {
        long end = now + Math.round(maxSeconds * 1e9);
        while (!condition.getAsBoolean()) {
            if (now >= end) {
                throw new AssertionError("condition not met within " + maxSeconds + " s");
            }
            step();
        }
    }

    /** Returns the simulated time [s]. */
    double seconds() {
        return now * 1e-9;
    }
}
