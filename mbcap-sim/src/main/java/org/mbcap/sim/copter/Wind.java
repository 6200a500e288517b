package org.mbcap.sim.copter;

/**
 * A uniform, constant wind, as SITL's SIM_WIND_DIR and SIM_WIND_SPD set it (reference §7.6;
 * turbulence stays 0 there too).
 *
 * @param fromDeg compass direction the wind blows from [deg], clockwise from north
 * @param speed wind speed [m/s]
 */
public record Wind(double fromDeg, double speed) {

    /** No wind. The direction is SITL's default (reference §7.6). */
    public static final Wind CALM = new Wind(180, 0);

    /** Checks the numbers. */
    public Wind {
        if (!Double.isFinite(fromDeg) || !(speed >= 0) || speed > 100) {
            throw new IllegalArgumentException("wind needs a finite direction and a speed in "
                    + "[0, 100] m/s: " + fromDeg + ", " + speed);
        }
    }

    /** Returns the east component of the air's velocity over the ground [m/s]. */
    public double east() {
        return -speed * Math.sin(Math.toRadians(fromDeg));
    }

    /** Returns the north component of the air's velocity over the ground [m/s]. */
    public double north() {
        return -speed * Math.cos(Math.toRadians(fromDeg));
    }
}
