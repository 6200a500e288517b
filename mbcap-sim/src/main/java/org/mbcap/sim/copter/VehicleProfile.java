package org.mbcap.sim.copter;

import java.util.List;
import java.util.Locale;
import java.util.Optional;

/**
 * Which ArduCopter the virtual copter flies like: its navigation generation, its parameter
 * defaults and the physics of the SITL airframe it was measured on
 * (docs/copter-test/README.md, data from ArduCopter 3.5.7 and 4.7 SITLs).
 *
 * <p>A profile is a small value others read by name: a scenario's {@code vehicle} field, the
 * SITL layer's start-up behaviour (issue 17) and {@code copter-test} all pick one of {@link
 * #ALL}.
 *
 * @param name the name scenarios use, {@code arducopter-3.5} or {@code arducopter-4}
 * @param generation whose navigation and control laws the autopilot runs
 * @param defaults the autopilot's parameter defaults (the autotest {@code copter.parm} values
 *     read back from that version's SITL)
 * @param airframe the simulated airframe: drag, attitude response, spool-up
 */
public record VehicleProfile(String name, Generation generation, CopterConfig defaults,
        AirframeModel airframe) {

    /** The navigation and control laws of one ArduCopter generation. */
    public enum Generation {
        /**
         * ArduCopter 3.5 (the paper's autopilot): AC_WPNav's leash-based straight-line
         * controller with "fast" waypoints, AC_PosControl's square-root position loop without
         * velocity feed-forward, BRAKE towards a stopping point, LOITER with its fake wind
         * resistance.
         */
        ARDUCOPTER_3_5,
        /**
         * ArduCopter 4.x: jerk- and snap-limited S-curves that overlap at corners only within
         * WPNAV_RADIUS, the position controller with velocity and acceleration feed-forward,
         * BRAKE by kinematic shaping, AC_Loiter's braking.
         */
        ARDUCOPTER_4
    }

    /**
     * ArduCopter 3.5.7's SITL quad: linear drag of g per 15 m/s of air speed (the SITL frame's
     * terminal velocity), ANGLE_MAX 45 deg, WPNAV_SPEED 5 m/s, WPNAV_ACCEL 1 m/s².
     */
    public static final VehicleProfile ARDUCOPTER_3_5 = new VehicleProfile("arducopter-3.5",
            Generation.ARDUCOPTER_3_5, CopterConfig.ARDUCOPTER_3_5_DEFAULTS,
            AirframeModel.SITL_3_5);

    /**
     * ArduCopter 4.7's SITL quad: its drag holds 10 m/s at the default ANGLE_MAX of 30 deg and
     * 14.7 m/s at 45 deg; WPNAV_SPEED 10 m/s, WPNAV_ACCEL 2.5 m/s², WPNAV_JERK 1 m/s³.
     */
    public static final VehicleProfile ARDUCOPTER_4 = new VehicleProfile("arducopter-4",
            Generation.ARDUCOPTER_4, CopterConfig.ARDUCOPTER_4_DEFAULTS, AirframeModel.SITL_4);

    /**
     * The profile a scenario flies unless it says otherwise: the paper's autopilot, so that
     * mbcap's published figures (Table 1, Table 4) are flown by the copter the paper flew and the
     * MBCAP-e preset's brake fit and corner tables (measured on 3.5.7) describe it.
     */
    public static final VehicleProfile DEFAULT = ARDUCOPTER_3_5;

    /** Every profile, by name order. */
    public static final List<VehicleProfile> ALL = List.of(ARDUCOPTER_3_5, ARDUCOPTER_4);

    /** Checks the fields are present. */
    public VehicleProfile {
        if (name == null || generation == null || defaults == null || airframe == null) {
            throw new IllegalArgumentException("a vehicle profile needs a name, a generation, "
                    + "defaults and an airframe");
        }
    }

    /** Returns the profile called {@code name} (case-insensitive), if there is one. */
    public static Optional<VehicleProfile> byName(String name) {
        if (name == null) {
            return Optional.empty();
        }
        String n = name.toLowerCase(Locale.ROOT);
        return ALL.stream().filter(p -> p.name.equals(n)).findFirst();
    }

    /** Returns the names, for messages: {@code arducopter-3.5, arducopter-4}. */
    public static String names() {
        return String.join(", ", ALL.stream().map(VehicleProfile::name).toList());
    }

    /**
     * Returns the highest air speed this profile's copter holds at lean limit
     * {@code angleMaxDeg} (ANGLE_MAX) with its airframe's drag [m/s], as
     * {@link VirtualCopter#maxAirSpeed()} does for one copter.
     */
    public double maxAirSpeed(double angleMaxDeg) {
        double lean = CopterConfig.GRAVITY * Math.tan(Math.toRadians(angleMaxDeg));
        return airframe.maxAirSpeed(generation == Generation.ARDUCOPTER_3_5
                ? PositionControl35.maxAccel(lean) : lean);
    }

    /** Tells whether this profile's autopilot has parameter {@code p}. */
    public boolean has(ArduParam p) {
        return p.inGeneration(generation);
    }

    @Override
    public String toString() {
        return name;
    }
}
