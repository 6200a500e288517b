package org.mbcap.sim.copter;

/**
 * Stops the copter in BRAKE, LOITER and LAND: a deceleration along the ground velocity of
 * v/τ + c·v², then a position hold where the speed falls under {@link #STOPPED_SPEED}.
 *
 * <p>Why this law. The MBCAP-e preset predicts with the LOITER fit of reference §1.3, which
 * grows about linearly with speed, 2.7 s per m/s at low speed and 1.9 s per m/s at high
 * speed, so neither a constant deceleration (distance ∝ v²) nor a pure time constant
 * (distance ∝ v) reproduces it. The v/τ term is the velocity "drag" ArduCopter's LOITER
 * applies when the sticks are released (AC_Loiter: LOIT_ACC_MAX·v/LOIT_SPEED); the c·v²
 * term shortens fast stops as the fit does. The airframe's lean limit caps the total.
 * τ = 3.0 s and c = 0.04 1/m with a 0.1 s command latency keep the distance from the call
 * to standstill (≤ 0.1 m/s) within 11 % of the fit from 2 to 15 m/s ({@link BrakeTest}).
 */
final class BrakeController {

    /** Below this ground speed [m/s] the stop ends and the copter holds where it is. */
    static final double STOPPED_SPEED = 0.05;

    private BrakeController() {
    }

    /**
     * Returns the deceleration magnitude [m/s²] at ground speed {@code speed} for a step of
     * {@code dt} s, never more than removes the speed within the step.
     */
    static double deceleration(double speed, double dt, CopterConfig c) {
        double d = speed / c.brakeTimeConstant() + c.brakeQuadratic() * speed * speed;
        return Math.min(d, speed / dt);
    }
}
