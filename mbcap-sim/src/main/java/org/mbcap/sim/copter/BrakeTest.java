package org.mbcap.sim.copter;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.mbcap.geo.UtmPoint;
import org.mbcap.protocol.BrakeModel;

/**
 * Measures how far the virtual copter travels when it brakes, against a brake fit: the data
 * of the paper's Fig. 4, and the check of reference Decision 2 that the preset's fit matches
 * how the copter really stops.
 *
 * <p>For each speed the copter takes off, flies a long straight leg at that planned speed in
 * calm air until its ground speed has been steady for {@value #STEADY_SECONDS} s, and is sent
 * BRAKE; the distance is the horizontal one from the position at the call (so it includes the
 * command latency) to where the ground speed first drops to {@value #STANDSTILL} m/s or less.
 */
public final class BrakeTest {

    /** Ground speed that counts as standing still [m/s]. */
    public static final double STANDSTILL = 0.1;
    /** How long the speed must stay within 1 % of the planned one before braking [s]. */
    public static final double STEADY_SECONDS = 2.0;
    private static final double ALTITUDE = 20;
    private static final double LEG = 2000;
    private static final double TIME_LIMIT = 600;

    /**
     * One measurement.
     *
     * @param speed planned (and steady) ground speed at the call [m/s]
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
     * Measures the stop from each of {@code speeds} [m/s] (each in 1..15) with config {@code
     * config}, physics step {@code dt} s, and compares it with {@code fit}.
     */
    public static List<Result> run(CopterConfig config, BrakeModel fit, List<Double> speeds,
            double dt) {
        List<Result> results = new ArrayList<>();
        for (double v : speeds) {
            results.add(measure(config, fit, v, dt));
        }
        return List.copyOf(results);
    }

    /** Measures the stop from one planned speed; see {@link #run}. */
    public static Result measure(CopterConfig config, BrakeModel fit, double speed, double dt) {
        CopterConfig c = config.withWpSpeed(speed).withMissionEnd(MissionEnd.HOLD);
        UtmPoint home = new UtmPoint(0, 0, 0);
        CopterMission mission = CopterMission.simple(home, ALTITUDE,
                List.of(new UtmPoint(LEG, 0, ALTITUDE)), true);
        VirtualCopter copter = new VirtualCopter(0, c, mission, Wind.CALM, GpsErrorModel.NONE,
                new SplittableRandom(0), 0);
        long step = Math.round(dt * 1e9);
        long limit = Math.round(TIME_LIMIT * 1e9);
        long t = 0;
        copter.arm();
        copter.startMission();
        double steady = 0;
        while (steady < STEADY_SECONDS) {
            t += step;
            copter.advance(t, dt);
            boolean atSpeed = copter.lastReachedSeq() >= 1
                    && Math.abs(copter.trueGroundSpeed() - speed) < 0.01 * speed;
            steady = atSpeed ? steady + dt : 0;
            if (t > limit) {
                throw new IllegalStateException("never flew steadily at " + speed + " m/s");
            }
        }
        UtmPoint at = copter.truePosition();
        copter.brake();
        do {
            t += step;
            copter.advance(t, dt);
            if (t > limit) {
                throw new IllegalStateException("never stopped from " + speed + " m/s");
            }
        } while (copter.trueGroundSpeed() > STANDSTILL);
        double measured = at.distance2d(copter.truePosition());
        double expected = fit.stoppingDistance(speed);
        return new Result(speed, measured, expected, (measured - expected) / expected);
    }
}
