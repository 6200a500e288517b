package org.mbcap.sim.copter;

import java.util.EnumSet;
import java.util.Optional;
import java.util.Set;
import java.util.function.BiFunction;
import java.util.function.ToDoubleFunction;
import org.mbcap.sim.copter.VehicleProfile.Generation;

/**
 * The ArduCopter parameters the virtual copter answers to by name, with ArduPilot's units
 * (mavlink-notes §2.7): what PARAM_SET and PARAM_VALUE carry for the SITL layer and what a
 * scenario's {@code copter} field sets. Each belongs to the generations that have it under that
 * name (3.5's WPNAV_LOIT_SPEED is 4.x's LOIT_SPEED); a copter refuses the others, as the real
 * autopilot does.
 */
public enum ArduParam {
    /** Horizontal waypoint speed [cm/s]. */
    WPNAV_SPEED(100, CopterConfig::wpSpeed, CopterConfig.Builder::wpSpeed, Gen.BOTH),
    /** Horizontal acceleration [cm/s²]. */
    WPNAV_ACCEL(100, CopterConfig::wpAccel, CopterConfig.Builder::wpAccel, Gen.BOTH),
    /** S-curve jerk [m/s³]. */
    WPNAV_JERK(1, CopterConfig::wpJerk, CopterConfig.Builder::wpJerk, Gen.FOUR),
    /** Waypoint radius [cm]. */
    WPNAV_RADIUS(100, CopterConfig::wpRadius, CopterConfig.Builder::wpRadius, Gen.BOTH),
    /** Corner acceleration, 0 for twice WPNAV_ACCEL [cm/s²]. */
    WPNAV_ACCEL_C(100, CopterConfig::cornerAccel, CopterConfig.Builder::cornerAccel, Gen.FOUR),
    /** Climb speed [cm/s]. */
    WPNAV_SPEED_UP(100, CopterConfig::climbSpeed, CopterConfig.Builder::climbSpeed, Gen.BOTH),
    /** Descent speed [cm/s]. */
    WPNAV_SPEED_DN(100, CopterConfig::descentSpeed, CopterConfig.Builder::descentSpeed,
            Gen.BOTH),
    /** Vertical acceleration [cm/s²]. */
    WPNAV_ACCEL_Z(100, CopterConfig::accelZ, CopterConfig.Builder::accelZ, Gen.BOTH),
    /** Horizontal jerk of the position controller [m/s³]. */
    PSC_JERK_XY(1, CopterConfig::jerkXY, CopterConfig.Builder::jerkXY, Gen.FOUR),
    /** Vertical jerk of the position controller [m/s³]. */
    PSC_JERK_Z(1, CopterConfig::jerkZ, CopterConfig.Builder::jerkZ, Gen.FOUR),
    /** LOITER speed (3.5) [cm/s]. */
    WPNAV_LOIT_SPEED(100, CopterConfig::loiterSpeed, CopterConfig.Builder::loiterSpeed,
            Gen.THREE_FIVE),
    /** LOITER acceleration (3.5) [cm/s²]. */
    WPNAV_LOIT_MAXA(100, CopterConfig::loiterAccel, CopterConfig.Builder::loiterAccel,
            Gen.THREE_FIVE),
    /** LOITER smallest deceleration (3.5) [cm/s²]. */
    WPNAV_LOIT_MINA(100, CopterConfig::loiterMinAccel, CopterConfig.Builder::loiterMinAccel,
            Gen.THREE_FIVE),
    /** LOITER jerk (3.5) [cm/s³]. */
    WPNAV_LOIT_JERK(100, CopterConfig::loiterJerk, CopterConfig.Builder::loiterJerk,
            Gen.THREE_FIVE),
    /** LOITER speed (4.x) [cm/s]. */
    LOIT_SPEED(100, CopterConfig::loiterSpeed, CopterConfig.Builder::loiterSpeed, Gen.FOUR),
    /** LOITER acceleration (4.x) [cm/s²]. */
    LOIT_ACC_MAX(100, CopterConfig::loiterAccel, CopterConfig.Builder::loiterAccel, Gen.FOUR),
    /** LOITER braking deceleration (4.x) [cm/s²]. */
    LOIT_BRK_ACCEL(100, CopterConfig::loiterBrakeAccel, CopterConfig.Builder::loiterBrakeAccel,
            Gen.FOUR),
    /** LOITER braking jerk (4.x) [cm/s³]. */
    LOIT_BRK_JERK(100, CopterConfig::loiterJerk, CopterConfig.Builder::loiterJerk, Gen.FOUR),
    /** LOITER braking delay (4.x) [s]. */
    LOIT_BRK_DELAY(1, CopterConfig::loiterBrakeDelay, CopterConfig.Builder::loiterBrakeDelay,
            Gen.FOUR),
    /** Final landing speed [cm/s]. */
    LAND_SPEED(100, CopterConfig::landSpeed, CopterConfig.Builder::landSpeed, Gen.BOTH),
    /** Height of the switch to LAND_SPEED (4.x; fixed 10 m in 3.5) [cm]. */
    LAND_ALT_LOW(100, CopterConfig::landAltLow, CopterConfig.Builder::landAltLow, Gen.FOUR),
    /** Lowest return altitude [cm]. */
    RTL_ALT(100, CopterConfig::rtlAltitude, CopterConfig.Builder::rtlAltitude, Gen.BOTH),
    /** Hover above home before the RTL descent [ms]. */
    RTL_LOIT_TIME(1000, CopterConfig::rtlLoiterSeconds, CopterConfig.Builder::rtlLoiterSeconds,
            Gen.BOTH),
    /** Lean limit [cdeg]. */
    ANGLE_MAX(100, CopterConfig::angleMaxDeg, CopterConfig.Builder::angleMaxDeg, Gen.BOTH),
    /** Auto-disarm delay on the ground [s]. */
    DISARM_DELAY(1, CopterConfig::disarmDelay, CopterConfig.Builder::disarmDelay, Gen.BOTH);

    /** Which generations have a parameter. */
    private enum Gen {
        BOTH(EnumSet.allOf(Generation.class)),
        THREE_FIVE(EnumSet.of(Generation.ARDUCOPTER_3_5)),
        FOUR(EnumSet.of(Generation.ARDUCOPTER_4));

        private final Set<Generation> generations;

        Gen(Set<Generation> generations) {
            this.generations = generations;
        }
    }

    private final double scale;
    private final ToDoubleFunction<CopterConfig> getter;
    private final BiFunction<CopterConfig.Builder, Double, CopterConfig.Builder> setter;
    private final Gen gen;

    ArduParam(double scale, ToDoubleFunction<CopterConfig> getter,
            BiFunction<CopterConfig.Builder, Double, CopterConfig.Builder> setter, Gen gen) {
        this.scale = scale;
        this.getter = getter;
        this.setter = setter;
        this.gen = gen;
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

    /** Tells whether generation {@code g}'s autopilot has this parameter. */
    public boolean inGeneration(Generation g) {
        return gen.generations.contains(g);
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
