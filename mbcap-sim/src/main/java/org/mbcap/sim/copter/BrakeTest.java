package org.mbcap.sim.copter;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.mbcap.geo.UtmPoint;
import org.mbcap.protocol.BrakeModel;

/**
 * Measures how far the virtual copter travels when it brakes, as the paper's Fig. 4 did, and
 * compares it with a brake fit: the MBCAP-e preset's (which the copter is not calibrated to;
 * reference Decision 2 as revised) or any other. {@link #fit} makes a fit of its own from the
 * measurements, for runs that want the protocol's prediction matched to the copter.
 *
 * <p>For each speed the copter takes off, flies a long straight leg at that planned speed in
 * calm air until its ground speed is steady (within 1 % of the planned speed for {@value
 * #STEADY_SECONDS} s, or no longer changing when the airframe cannot reach it), and is sent
 * BRAKE; the distance is the one along the flight direction from the position at the call (so
 * it includes the command latency) to where the speed along that direction first drops to
 * {@value #STANDSTILL} m/s or less (where it stops, even if it then rolls back, as 3.5's BRAKE
 * does from 8 m/s up).
 */
public final class BrakeTest {

    /** Ground speed that counts as standing still [m/s]. */
    public static final double STANDSTILL = 0.1;
    /** How long the speed must stay within 1 % of the planned one before braking [s]. */
    public static final double STEADY_SECONDS = 2.0;
    /** Where the pieces of a fit of our own start [m/s]. */
    private static final double[] FIT_BREAKS = {0, 5, 10};
    private static final double ALTITUDE = 20;
    private static final double LEG = 8000;
    private static final double TIME_LIMIT = 900;

    /**
     * One measurement.
     *
     * @param speed steady ground speed at the call [m/s] (the planned one, unless the airframe
     *     cannot fly that fast)
     * @param measuredDistance distance from the call to standstill [m]
     * @param fitDistance the fit's stopping distance at that speed [m]
     * @param relativeError (measured − fit) / fit
     */
    public record Result(double speed, double measuredDistance, double fitDistance,
            double relativeError) {
        /** Checks the numbers are finite. */
        public Result {
            if (!Double.isFinite(speed) || !Double.isFinite(measuredDistance)
                    || !Double.isFinite(fitDistance) || !Double.isFinite(relativeError)) {
                throw new IllegalArgumentException("brake test result must be finite");
            }
        }
    }

    private BrakeTest() {
    }

    /**
     * Measures the stop from each of {@code speeds} [m/s] (each in 1..15) of a {@code profile}
     * copter with config {@code config}, physics step {@code dt} s, and compares it with {@code
     * fit}.
     */
    public static List<Result> run(VehicleProfile profile, CopterConfig config, BrakeModel fit,
            List<Double> speeds, double dt) {
        List<Result> results = new ArrayList<>();
        for (double v : speeds) {
            results.add(measure(profile, config, fit, v, dt));
        }
        return List.copyOf(results);
    }

    /** Measures the stop from one planned speed; see {@link #run}. */
    public static Result measure(VehicleProfile profile, CopterConfig config, BrakeModel fit,
            double speed, double dt) {
        CopterConfig c = config.withWpSpeed(speed).withMissionEnd(MissionEnd.HOLD);
        UtmPoint home = new UtmPoint(0, 0, 0);
        CopterMission mission = CopterMission.simple(home, ALTITUDE,
                List.of(new UtmPoint(LEG, 0, ALTITUDE)), true);
        VirtualCopter copter = new VirtualCopter(0, profile, c, mission, Wind.CALM,
                GpsErrorModel.NONE, new SplittableRandom(0), 0);
        long step = Math.round(dt * 1e9);
        long limit = Math.round(TIME_LIMIT * 1e9);
        long t = 0;
        copter.arm();
        copter.startMission();
        double steady = 0;
        int window = (int) Math.round(3 / dt);
        double[] recent = new double[window];
        int count = 0;
        double flatAfter = speed / c.wpAccel() + 5;
        double flying = 0;
        while (true) {
            t += step;
            copter.advance(t, dt);
            double v = copter.trueGroundSpeed();
            boolean up = copter.lastReachedSeq() >= 1;
            flying = up ? flying + dt : 0;
            steady = up && Math.abs(v - speed) < 0.01 * speed ? steady + dt : 0;
            double old = recent[count % window];
            recent[count % window] = v;
            count++;
            boolean flat = flying > flatAfter && count > window && Math.abs(v - old) < 0.003;
            if (steady >= STEADY_SECONDS || flat) {
                break;
            }
            if (t > limit) {
                throw new IllegalStateException("never flew steadily at " + speed + " m/s");
            }
        }
        UtmPoint at = copter.truePosition();
        // The leg runs east, so the flight direction is +x; the fit is read at the speed the
        // copter has at the call.
        double v0 = copter.trueGroundSpeed();
        copter.brake();
        double prevAlong = v0;
        double prevD = 0;
        double measured;
        while (true) {
            t += step;
            copter.advance(t, dt);
            double d = copter.truePosition().x() - at.x();
            double along = copter.trueVelocityEast();
            if (along <= STANDSTILL) {
                double w = (prevAlong - STANDSTILL) / (prevAlong - along);
                measured = prevD + w * (d - prevD);
                break;
            }
            prevAlong = along;
            prevD = d;
            if (t > limit) {
                throw new IllegalStateException("never stopped from " + speed + " m/s");
            }
        }
        double expected = fit.stoppingDistance(v0);
        return new Result(v0, measured, expected, (measured - expected) / expected);
    }

    /**
     * Returns a brake fit of the copter's own: a least-squares line per speed band (from 0, 5
     * and 10 m/s; a band with fewer than two distinct speeds, as above a copter's top speed,
     * is left to the band below), in the table format of the preset's {@code brakeModel}
     * (reference §1.3).
     *
     * @throws IllegalArgumentException if the first band has fewer than two speeds
     */
    public static BrakeModel fit(List<Result> results) {
        List<BrakeModel.Piece> pieces = new ArrayList<>();
        for (int b = 0; b < FIT_BREAKS.length; b++) {
            double lo = FIT_BREAKS[b];
            double hi = b + 1 < FIT_BREAKS.length ? FIT_BREAKS[b + 1] : Double.MAX_VALUE;
            double n = 0;
            double sx = 0;
            double sy = 0;
            double sxx = 0;
            double sxy = 0;
            for (Result r : results) {
                // A band's line also fits its upper edge, so the pieces meet.
                if (r.speed() >= lo && r.speed() <= hi) {
                    n++;
                    sx += r.speed();
                    sy += r.measuredDistance();
                    sxx += r.speed() * r.speed();
                    sxy += r.speed() * r.measuredDistance();
                }
            }
            double den = n * sxx - sx * sx;
            if (n < 2 || den < 1e-9 * n * n) {
                if (b == 0) {
                    throw new IllegalArgumentException("a brake fit needs two speeds below "
                            + hi + " m/s");
                }
                continue;
            }
            double slope = (n * sxy - sx * sy) / den;
            pieces.add(new BrakeModel.Piece(lo, slope, (sy - slope * sx) / n));
        }
        return new BrakeModel(pieces);
    }
}
