package org.mbcap.sim.copter;

import java.util.Optional;
import java.util.function.BiFunction;
import java.util.function.ToDoubleFunction;

/**
 * The ArduCopter parameters the virtual copter answers to by name, with ArduPilot's units
 * (mavlink-notes §2.7): what PARAM_SET and PARAM_VALUE carry for the SITL layer.
 */
public enum ArduParam {
    /** Horizontal waypoint speed [cm/s]. */
    WPNAV_SPEED(100, CopterConfig::wpSpeed, CopterConfig.Builder::wpSpeed),
    /** Horizontal acceleration [cm/s²]. */
    WPNAV_ACCEL(100, CopterConfig::wpAccel, CopterConfig.Builder::wpAccel),
    /** S-curve jerk [m/s³]. */
    WPNAV_JERK(1, CopterConfig::wpJerk, CopterConfig.Builder::wpJerk),
    /** Waypoint radius [cm]. */
    WPNAV_RADIUS(100, CopterConfig::wpRadius, CopterConfig.Builder::wpRadius),
    /** Climb speed [cm/s]. */
    WPNAV_SPEED_UP(100, CopterConfig::climbSpeed, CopterConfig.Builder::climbSpeed),
    /** Descent speed [cm/s]. */
    WPNAV_SPEED_DN(100, CopterConfig::descentSpeed, CopterConfig.Builder::descentSpeed),
    /** Vertical acceleration [cm/s²]. */
    WPNAV_ACCEL_Z(100, CopterConfig::accelZ, CopterConfig.Builder::accelZ),
    /** Final landing speed [cm/s]. */
    LAND_SPEED(100, CopterConfig::landSpeed, CopterConfig.Builder::landSpeed),
    /** Height of the switch to LAND_SPEED [cm]. */
    LAND_ALT_LOW(100, CopterConfig::landAltLow, CopterConfig.Builder::landAltLow),
    /** Lowest return altitude [cm]. */
    RTL_ALT(100, CopterConfig::rtlAltitude, CopterConfig.Builder::rtlAltitude),
    /** Hover above home before the RTL descent [ms]. */
    RTL_LOIT_TIME(1000, CopterConfig::rtlLoiterSeconds, CopterConfig.Builder::rtlLoiterSeconds),
    /** Lean limit [cdeg]. */
    ANGLE_MAX(100, CopterConfig::angleMaxDeg, CopterConfig.Builder::angleMaxDeg),
    /** Auto-disarm delay on the ground [s]. */
    DISARM_DELAY(1, CopterConfig::disarmDelay, CopterConfig.Builder::disarmDelay);

    private final double scale;
    private final ToDoubleFunction<CopterConfig> getter;
    private final BiFunction<CopterConfig.Builder, Double, CopterConfig.Builder> setter;

    ArduParam(double scale, ToDoubleFunction<CopterConfig> getter,
            BiFunction<CopterConfig.Builder, Double, CopterConfig.Builder> setter) {
        this.scale = scale;
        this.getter = getter;
        this.setter = setter;
    }

    /** Returns the parameter called {@code name}, if the model has it. */
    public static Optional<ArduParam> byName(String name) {
        for (ArduParam p : values()) {
            if (p.name().equals(name)) {
                return Optional.of(p);
            }
        }
        return Optional.empty();
    }

    /** Returns the parameter's value in {@code config}, in ArduPilot's unit. */
    public double read(CopterConfig config) {
        return getter.applyAsDouble(config) * scale;
    }

    /**
     * Returns {@code config} with the parameter set to {@code value} (ArduPilot's unit), or
     * empty when the model does not support that value.
     */
    public Optional<CopterConfig> write(CopterConfig config, double value) {
        if (!Double.isFinite(value)) {
            return Optional.empty();
        }
        try {
            return Optional.of(setter.apply(config.toBuilder(), value / scale).build());
        } catch (IllegalArgumentException outOfRange) {
            return Optional.empty();
        }
    }
}
