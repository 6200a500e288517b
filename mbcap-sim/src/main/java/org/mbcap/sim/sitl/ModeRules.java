package org.mbcap.sim.sitl;

import java.util.Optional;
import org.mbcap.copter.FlightMode;

/**
 * ArduCopter's rules about flight modes as MAVLink sees them: the HEARTBEAT base_mode formula,
 * which modes allow arming and a user take-off, and which the virtual copter can fly.
 */
public final class ModeRules {

    /** MAV_MODE_FLAG_CUSTOM_MODE_ENABLED. */
    public static final int CUSTOM_MODE_ENABLED = 1;
    /** MAV_MODE_FLAG_GUIDED_ENABLED. */
    public static final int GUIDED_ENABLED = 8;
    /** MAV_MODE_FLAG_STABILIZE_ENABLED. */
    public static final int STABILIZE_ENABLED = 16;
    /** MAV_MODE_FLAG_MANUAL_INPUT_ENABLED. */
    public static final int MANUAL_INPUT_ENABLED = 64;
    /** MAV_MODE_FLAG_SAFETY_ARMED. */
    public static final int SAFETY_ARMED = 128;
    /** AUTO_OPTIONS bit: arming in AUTO is allowed. */
    public static final int AUTO_ALLOW_ARMING = 1;
    /** AUTO_OPTIONS bit: AUTO takes off without the throttle being raised. */
    public static final int AUTO_TAKEOFF_WITHOUT_THROTTLE = 2;

    /** ArduCopter's mode names by number (mavlink-notes §1.4), for messages. */
    private static final String[] NAMES = {"STABILIZE", "ACRO", "ALT_HOLD", "AUTO", "GUIDED",
        "LOITER", "RTL", "CIRCLE", null, "LAND", null, "DRIFT", null, "SPORT", "FLIP",
        "AUTOTUNE", "POSHOLD", "BRAKE", "THROW", "AVOID_ADSB", "GUIDED_NOGPS", "SMART_RTL",
        "FLOWHOLD", "FOLLOW", "ZIGZAG", "SYSTEMID", "AUTOROTATE", "AUTO_RTL"};

    private ModeRules() {
    }

    /** Returns the mode with ArduCopter number {@code customMode}, if the model has it. */
    public static Optional<FlightMode> mode(long customMode) {
        FlightMode m = FlightMode.fromCustomMode(customMode);
        return m == FlightMode.UNKNOWN ? Optional.empty() : Optional.of(m);
    }

    /** Tells whether ArduCopter has a mode with this number at all. */
    public static boolean exists(long customMode) {
        return customMode >= 0 && customMode < NAMES.length && NAMES[(int) customMode] != null;
    }

    /** Returns ArduCopter's name of mode {@code customMode}, or its number. */
    public static String name(long customMode) {
        return exists(customMode) ? NAMES[(int) customMode] : Long.toString(customMode);
    }

    /**
     * Returns HEARTBEAT.base_mode ({@code GCS_MAVLINK_Copter::base_mode}; mavlink-notes §2.1):
     * CUSTOM_MODE_ENABLED, STABILIZE_ENABLED and MANUAL_INPUT_ENABLED always, GUIDED_ENABLED
     * while the horizontal position controller runs, SAFETY_ARMED when armed. SITL 3.5.7 gave
     * 81 (STABILIZE, disarmed), 89 (GUIDED, disarmed) and 217 (AUTO, armed).
     */
    public static int baseMode(FlightMode mode, boolean armed) {
        int b = CUSTOM_MODE_ENABLED | STABILIZE_ENABLED | MANUAL_INPUT_ENABLED;
        if (usesPositionControl(mode)) {
            b |= GUIDED_ENABLED;
        }
        if (armed) {
            b |= SAFETY_ARMED;
        }
        return b;
    }

    /** Tells whether the mode runs the horizontal position controller. */
    public static boolean usesPositionControl(FlightMode mode) {
        return switch (mode) {
            case AUTO, GUIDED, LOITER, RTL, CIRCLE, LAND, POSHOLD, BRAKE, SMART_RTL -> true;
            default -> false;
        };
    }

    /**
     * Tells whether the motors may be armed in {@code mode} ({@code Mode::allows_arming}): not
     * in RTL, LAND, BRAKE, CIRCLE or SMART_RTL, and in AUTO only with AUTO_OPTIONS bit 0.
     */
    public static boolean allowsArming(FlightMode mode, int autoOptions) {
        return switch (mode) {
            case STABILIZE, ALT_HOLD, GUIDED, LOITER, POSHOLD -> true;
            case AUTO -> (autoOptions & AUTO_ALLOW_ARMING) != 0;
            default -> false;
        };
    }

    /** Tells whether MAV_CMD_NAV_TAKEOFF works in {@code mode} ({@code has_user_takeoff}). */
    public static boolean hasUserTakeoff(FlightMode mode) {
        return switch (mode) {
            case GUIDED, LOITER, ALT_HOLD, POSHOLD -> true;
            default -> false;
        };
    }

    /**
     * Tells whether the virtual copter can be switched to {@code mode} in the air. STABILIZE
     * (no pilot: the throttle would be at zero), CIRCLE and SMART_RTL are not modelled; ALT_HOLD
     * and POSHOLD hold position, as with centred sticks.
     */
    public static boolean flyableInAir(FlightMode mode) {
        return switch (mode) {
            case AUTO, GUIDED, LOITER, RTL, LAND, BRAKE, ALT_HOLD, POSHOLD -> true;
            default -> false;
        };
    }

    /** Tells whether the virtual copter accepts {@code mode} on the ground. */
    public static boolean selectableOnGround(FlightMode mode) {
        return switch (mode) {
            case STABILIZE, ALT_HOLD, AUTO, GUIDED, LOITER, RTL, LAND, POSHOLD, BRAKE -> true;
            default -> false;
        };
    }
}
