package org.mbcap.sim.copter;

/**
 * The physics of a simulated airframe, as the SITL of a vehicle profile has it
 * (docs/copter-test/README.md): how air drag grows with air speed, how fast the attitude (and
 * with it the horizontal thrust) follows what the controllers ask, and how long the motors take
 * to lift the copter off after a take-off command.
 *
 * <p>The drag acceleration is {@code (linear + quadratic·|va|)·va} for the velocity {@code va}
 * relative to the air. The attitude is shaped per axis as ArduCopter's attitude controller
 * shapes its angle targets: a square-root controller of gain {@code attitudeGain} whose angular
 * acceleration is capped at {@code attitudeAccel}, expressed on the thrust acceleration g·tan θ
 * so that no trigonometry runs per step.
 *
 * @param dragLinear linear drag coefficient [1/s]
 * @param dragQuadratic quadratic drag coefficient [1/m]
 * @param attitudeGain gain of the attitude shaping [1/s]
 * @param attitudeAccel largest angular acceleration of roll and pitch [rad/s²]
 * @param spoolUp from the take-off command to the start of the climb: motor spool-up and the
 *     take-off throttle ramp [s]
 */
public record AirframeModel(double dragLinear, double dragQuadratic, double attitudeGain,
        double attitudeAccel, double spoolUp) {

    /**
     * ArduCopter 3.5.7's SITL multicopter frame: drag g·va/15 m/s (its terminal velocity of
     * 15 m/s at a 45 deg lean). The attitude response (gain 4.5, the default ATC_ANG_*_P, and
     * 200 deg/s²) and the spool-up of 2.65 s are what reproduce the measured stops and the
     * 16 s from arming to 27 m.
     */
    public static final AirframeModel SITL_3_5 = new AirframeModel(
            CopterConfig.GRAVITY / 15.0, 0, 4.5, Math.toRadians(200), 2.65);

    /**
     * ArduCopter 4.7's SITL quad: drag 0.391·va + 0.0175·va|va|, which holds 10.0 m/s at
     * ANGLE_MAX 30 deg and 14.7 m/s at 45 deg as measured; a slower attitude response (gain
     * 2.5, 300 deg/s²) and a 2.45 s spool-up.
     */
    public static final AirframeModel SITL_4 = new AirframeModel(0.391, 0.01752, 2.5,
            Math.toRadians(300), 2.45);

    /** Checks the numbers are usable. */
    public AirframeModel {
        if (!(dragLinear >= 0) || !(dragQuadratic >= 0) || !(dragLinear + dragQuadratic > 0)
                || !(attitudeGain > 0) || !(attitudeAccel > 0) || !(spoolUp >= 0)
                || Double.isInfinite(dragLinear + dragQuadratic + attitudeGain + attitudeAccel
                        + spoolUp)) {
            throw new IllegalArgumentException("airframe: drag >= 0 (not both 0), attitude "
                    + "gain and acceleration > 0, spool-up >= 0");
        }
    }

    /** Returns the drag deceleration at air speed {@code airSpeed} [m/s²]. */
    public double drag(double airSpeed) {
        return (dragLinear + dragQuadratic * airSpeed) * airSpeed;
    }

    /**
     * Returns the highest air speed the airframe holds with horizontal thrust {@code thrust}
     * [m/s² of acceleration]: where drag equals it.
     */
    public double maxAirSpeed(double thrust) {
        if (dragQuadratic == 0) {
            return thrust / dragLinear;
        }
        double a = dragLinear;
        double b = dragQuadratic;
        return (-a + Math.sqrt(a * a + 4 * b * thrust)) / (2 * b);
    }
}
