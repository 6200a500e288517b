package org.mbcap.sim.sitl;

/**
 * The virtual copter's battery, as simple as ArduPilot SITL's: a 3S LiPo of BATT_CAPACITY mAh
 * that reads 12.6 V full (SIM_BATT_VOLTAGE) and 10.5 V empty, linear in the charge left, with
 * a small sag under load. The draw is 1 A armed on the ground and 12 A in the air, more when
 * climbing; it is an estimate for ground stations' battery displays, not a power model.
 *
 * <p>Single-threaded: its owner ({@link SitlCopter}) serialises access.
 */
final class SitlBattery {

    /** Open-circuit voltage full and empty [V]. */
    static final double FULL_VOLTS = 12.6;
    static final double EMPTY_VOLTS = 10.5;
    /** Draw armed on the ground, and hovering [A]. */
    static final double IDLE_AMPS = 1.0;
    static final double HOVER_AMPS = 12.0;
    /** Extra draw per m/s of climb [A]. */
    private static final double CLIMB_AMPS = 2.0;
    /** Voltage sag per ampere [V/A]. */
    private static final double SAG = 0.01;

    /**
     * One reading.
     *
     * @param voltage the terminal voltage [V]
     * @param current the draw [A]
     * @param consumedMah the charge used since boot [mAh]
     * @param consumedWh the energy used since boot [Wh]
     * @param remaining the charge left [%], 0-100
     */
    record Reading(double voltage, double current, double consumedMah, double consumedWh,
            int remaining) {
    }

    private double current;
    private double consumedMah;
    private double consumedWh;

    /** Draws for {@code dt} seconds. */
    void advance(double dt, boolean armed, boolean flying, double climbRate,
            double capacityMah) {
        current = !armed ? 0 : !flying ? IDLE_AMPS
                : HOVER_AMPS + CLIMB_AMPS * Math.max(0, climbRate);
        consumedMah += current * dt / 3.6;
        consumedWh += current * voltage(capacityMah) * dt / 3600;
    }

    /** Returns the reading now, for a battery of {@code capacityMah}. */
    Reading reading(double capacityMah) {
        return new Reading(voltage(capacityMah), current, consumedMah, consumedWh,
                (int) Math.round(100 * left(capacityMah)));
    }

    private double left(double capacityMah) {
        return capacityMah <= 0 ? 1 : Math.max(0, Math.min(1, 1 - consumedMah / capacityMah));
    }

    private double voltage(double capacityMah) {
        return EMPTY_VOLTS + (FULL_VOLTS - EMPTY_VOLTS) * left(capacityMah) - SAG * current;
    }
}
