package org.mbcap.sim.sitl;

import io.dronefleet.mavlink.common.MavMissionResult;
import java.util.Map;

/**
 * What ArduCopter keeps of an uploaded mission item ({@code AP_Mission::mavlink_int_to_mission_cmd}
 * and {@code mission_cmd_to_mavlink_int}), so a download returns what the real vehicle would:
 * only the parameters a command uses, as the integer types it stores them in; the INT frames
 * folded into their plain twins; the altitude in whole centimetres. The commands are those of
 * a copter mission (navigation, conditions, DO_JUMP, DO_CHANGE_SPEED, ...); any other is
 * refused with MAV_MISSION_UNSUPPORTED, as ArduPilot refuses a command it does not know.
 */
public final class MissionItemCodec {

    /** LOCATION_ALT_MAX_M: the largest altitude a Location holds [m]. */
    private static final float ALT_MAX = 83_000;

    /** How one parameter is stored. */
    private enum Param {
        /** Not stored: downloads as 0. */
        NONE,
        /** A float, kept as it is. */
        FLOAT,
        /** An unsigned 16-bit integer. */
        UINT16,
        /** A signed 16-bit integer. */
        INT16,
        /** An unsigned 8-bit integer. */
        UINT8,
        /** A signed 8-bit integer. */
        INT8,
        /** A direction bit (negative = counter-clockwise): downloads as -1 or 1. */
        DIRECTION,
        /** A flag set by a positive value: downloads as 0 or 1. */
        POSITIVE_FLAG,
        /** A magnitude as UINT16 and a direction bit: downloads as ±magnitude. */
        SIGNED_MAGNITUDE
    }

    private record Spec(boolean location, Param p1, Param p2, Param p3, Param p4,
            boolean p4MayBeNan) {
    }

    private static final Spec NAV_POINT = new Spec(true, Param.UINT16, Param.NONE, Param.NONE,
            Param.NONE, true);

    private static final Map<Integer, Spec> SPECS = Map.ofEntries(
            Map.entry(16, NAV_POINT),                                      // NAV_WAYPOINT
            Map.entry(17, new Spec(true, Param.NONE, Param.NONE, Param.SIGNED_MAGNITUDE,
                    Param.NONE, false)),                                   // NAV_LOITER_UNLIM
            Map.entry(19, new Spec(true, Param.UINT16, Param.NONE, Param.DIRECTION,
                    Param.POSITIVE_FLAG, false)),                          // NAV_LOITER_TIME
            Map.entry(20, new Spec(false, Param.NONE, Param.NONE, Param.NONE, Param.NONE,
                    false)),                                               // NAV_RETURN_TO_LAUNCH
            Map.entry(21, new Spec(true, Param.UINT16, Param.NONE, Param.NONE, Param.DIRECTION,
                    true)),                                                // NAV_LAND
            Map.entry(22, NAV_POINT),                                      // NAV_TAKEOFF
            Map.entry(82, new Spec(true, Param.UINT16, Param.NONE, Param.NONE, Param.NONE,
                    false)),                                               // NAV_SPLINE_WAYPOINT
            Map.entry(112, new Spec(false, Param.FLOAT, Param.NONE, Param.NONE, Param.NONE,
                    false)),                                               // CONDITION_DELAY
            Map.entry(114, new Spec(false, Param.FLOAT, Param.NONE, Param.NONE, Param.NONE,
                    false)),                                               // CONDITION_DISTANCE
            Map.entry(115, new Spec(false, Param.FLOAT, Param.FLOAT, Param.INT8, Param.UINT8,
                    false)),                                               // CONDITION_YAW
            Map.entry(177, new Spec(false, Param.UINT16, Param.INT16, Param.NONE, Param.NONE,
                    false)),                                               // DO_JUMP
            Map.entry(178, new Spec(false, Param.UINT8, Param.FLOAT, Param.FLOAT, Param.NONE,
                    false)),                                               // DO_CHANGE_SPEED
            Map.entry(179, new Spec(true, Param.UINT16, Param.NONE, Param.NONE, Param.NONE,
                    false)),                                               // DO_SET_HOME
            Map.entry(181, new Spec(false, Param.UINT8, Param.UINT8, Param.NONE, Param.NONE,
                    false)),                                               // DO_SET_RELAY
            Map.entry(183, new Spec(false, Param.UINT8, Param.UINT16, Param.NONE, Param.NONE,
                    false)),                                               // DO_SET_SERVO
            Map.entry(189, new Spec(true, Param.NONE, Param.NONE, Param.NONE, Param.NONE,
                    false)),                                               // DO_LAND_START
            Map.entry(201, new Spec(true, Param.UINT16, Param.NONE, Param.NONE, Param.NONE,
                    false)));                                              // DO_SET_ROI

    /**
     * An item as it arrives (MISSION_ITEM_INT's fields; a MISSION_ITEM is converted first).
     *
     * @param command MAV_CMD
     * @param frame MAV_FRAME
     * @param param1 param1
     * @param param2 param2
     * @param param3 param3
     * @param param4 param4
     * @param x latitude [degE7]
     * @param y longitude [degE7]
     * @param z altitude [m]
     */
    public record Wire(int command, int frame, float param1, float param2, float param3,
            float param4, int x, int y, float z) {
    }

    /**
     * The outcome of storing an item: the item, or the MISSION_ACK result that refuses it.
     *
     * @param item the stored item when {@code result} is ACCEPTED, otherwise null
     * @param result MAV_MISSION_RESULT
     */
    public record Stored(MissionItem item, MavMissionResult result) {

        /** Tells whether the item was accepted. */
        public boolean accepted() {
            return result == MavMissionResult.MAV_MISSION_ACCEPTED;
        }
    }

    private MissionItemCodec() {
    }

    /** Stores {@code w} as AP_Mission would, or says why it refuses it. */
    public static Stored store(Wire w) {
        Spec spec = SPECS.get(w.command());
        MavMissionResult nan = checkNumbers(w, spec != null && spec.p4MayBeNan());
        if (nan != null) {
            return refused(nan);
        }
        if (w.command() <= 1) {
            return refused(MavMissionResult.MAV_MISSION_INVALID);
        }
        if (spec == null) {
            return refused(MavMissionResult.MAV_MISSION_UNSUPPORTED);
        }
        float p1 = keep(spec.p1(), w.param1());
        float p2 = keep(spec.p2(), w.param2());
        float p3 = keep(spec.p3(), w.param3());
        float p4 = keep(spec.p4(), w.param4());
        if (!spec.location()) {
            return new Stored(new MissionItem(w.command(), MissionItem.FRAME_GLOBAL, p1, p2, p3,
                    p4, 0, 0, 0, false), MavMissionResult.MAV_MISSION_ACCEPTED);
        }
        if (Math.abs((long) w.x()) > 900_000_000L) {
            return refused(MavMissionResult.MAV_MISSION_INVALID_PARAM5_X);
        }
        if (Math.abs((long) w.y()) > 1_800_000_000L) {
            return refused(MavMissionResult.MAV_MISSION_INVALID_PARAM6_Y);
        }
        if (Float.isNaN(w.z()) || Math.abs(w.z()) >= ALT_MAX) {
            return refused(MavMissionResult.MAV_MISSION_INVALID_PARAM7);
        }
        int frame;
        switch (w.frame()) {
            case 0, 2, 5 -> frame = MissionItem.FRAME_GLOBAL;      // GLOBAL, MISSION, GLOBAL_INT
            case 3, 6 -> frame = MissionItem.FRAME_RELATIVE;       // GLOBAL_RELATIVE_ALT(_INT)
            case 10, 11 -> frame = MissionItem.FRAME_TERRAIN;      // GLOBAL_TERRAIN_ALT(_INT)
            default -> {
                return refused(MavMissionResult.MAV_MISSION_UNSUPPORTED_FRAME);
            }
        }
        // Location.alt is whole centimetres: alt = z * 100 (float), downloaded as alt * 0.01.
        int altCm = (int) (w.z() * 100.0f);
        return new Stored(new MissionItem(w.command(), frame, p1, p2, p3, p4, w.x(), w.y(),
                altCm * 0.01f, true), MavMissionResult.MAV_MISSION_ACCEPTED);
    }

    /**
     * Converts MISSION_ITEM's float latitude and longitude to degE7 as ArduPilot does ({@code
     * convert_MISSION_ITEM_to_MISSION_ITEM_INT}); returns null for an out-of-range one, with
     * the refusal in {@code refusal[0]}.
     */
    public static Wire fromFloat(int command, int frame, float p1, float p2, float p3, float p4,
            float lat, float lon, float z, MavMissionResult[] refusal) {
        if (!(Math.abs(lat) <= 90)) {
            refusal[0] = MavMissionResult.MAV_MISSION_INVALID_PARAM5_X;
            return null;
        }
        if (!(Math.abs(lon) <= 180)) {
            refusal[0] = MavMissionResult.MAV_MISSION_INVALID_PARAM6_Y;
            return null;
        }
        return new Wire(command, frame, p1, p2, p3, p4, (int) (lat * 1.0e7f),
                (int) (lon * 1.0e7f), z);
    }

    /** Returns the latitude or longitude of a stored item as MISSION_ITEM's float [deg]. */
    public static float toFloatDegrees(int degE7) {
        return degE7 * 1.0e-7f;
    }

    private static Stored refused(MavMissionResult r) {
        return new Stored(null, r);
    }

    /** {@code AP_Mission::sanity_check_params}: no NaN (but a permitted param4) and no Inf. */
    private static MavMissionResult checkNumbers(Wire w, boolean p4MayBeNan) {
        if (Float.isNaN(w.param1()) || Float.isInfinite(w.param1())) {
            return MavMissionResult.MAV_MISSION_INVALID_PARAM1;
        }
        if (Float.isNaN(w.param2()) || Float.isInfinite(w.param2())) {
            return MavMissionResult.MAV_MISSION_INVALID_PARAM2;
        }
        if (Float.isNaN(w.param3()) || Float.isInfinite(w.param3())) {
            return MavMissionResult.MAV_MISSION_INVALID_PARAM3;
        }
        if ((!p4MayBeNan && Float.isNaN(w.param4())) || Float.isInfinite(w.param4())) {
            return MavMissionResult.MAV_MISSION_INVALID_PARAM4;
        }
        return null;
    }

    private static float keep(Param how, float v) {
        return switch (how) {
            case NONE -> 0;
            case FLOAT -> v;
            case UINT16 -> clamp(v, 0, 65_535);
            case INT16 -> clamp(v, Short.MIN_VALUE, Short.MAX_VALUE);
            case UINT8 -> clamp(v, 0, 255);
            case INT8 -> clamp(v, Byte.MIN_VALUE, Byte.MAX_VALUE);
            case DIRECTION -> v < 0 ? -1 : 1;
            case POSITIVE_FLAG -> v > 0 ? 1 : 0;
            case SIGNED_MAGNITUDE -> Math.copySign(clamp(Math.abs(v), 0, 65_535), v < 0 ? -1 : 1);
        };
    }

    /** A C float-to-integer conversion: truncation, here within the type's range. */
    private static float clamp(float v, int min, int max) {
        if (Float.isNaN(v)) {
            return 0;
        }
        return Math.max(min, Math.min(max, (int) v));
    }
}
