package org.mbcap.sim.sitl;

import org.mbcap.copter.FlightMode;
import org.mbcap.geo.GeoPoint;

/**
 * One snapshot of a virtual copter as its telemetry reports it, taken under the copter's lock
 * and then encoded without it ({@link TelemetryMessages}).
 *
 * @param timeBootMs vehicle time since boot [ms]
 * @param unixMicros the vehicle's UTC time [µs since 1970] (SYSTEM_TIME, GPS_RAW_INT)
 * @param position the position, altitude above mean sea level
 * @param relativeAltitude height above home [m]
 * @param local position from the EKF origin, north-east-down [m]
 * @param velocity velocity, north-east-down [m/s]
 * @param heading compass heading [rad], clockwise from true north, in [0, 2π)
 * @param roll bank [rad], right wing down positive
 * @param pitch pitch [rad], nose up positive
 * @param throttle throttle [%]
 * @param mode the flight mode reported
 * @param armed whether the motors are armed
 * @param landed whether the copter is on the ground (ArduCopter's land_complete)
 * @param missionSeq MISSION_CURRENT.seq
 * @param missionTotal MISSION_CURRENT.total: the items without home
 * @param missionState MISSION_CURRENT.mission_state (MISSION_STATE: 1 none .. 5 complete)
 * @param home the home position, altitude above mean sea level
 * @param homeLocal the home from the EKF origin, north-east-down [m]
 * @param gpsFix whether the GPS has a 3-D fix yet (before, positions are 0,0)
 * @param homeSet whether home is known yet (before, no HOME_POSITION is sent)
 * @param ekfFlags the EKF_STATUS_REPORT flags
 * @param prearmOk whether an arm would be accepted (SYS_STATUS's pre-arm check bit, 4.x)
 * @param battery the battery (SYS_STATUS, BATTERY_STATUS)
 */
public record VehicleState(long timeBootMs, long unixMicros, GeoPoint position,
        double relativeAltitude, LocalFrame.Ned local, LocalFrame.Ned velocity, double heading,
        double roll, double pitch, int throttle, FlightMode mode, boolean armed, boolean landed,
        int missionSeq, int missionTotal, int missionState, GeoPoint home,
        LocalFrame.Ned homeLocal, boolean gpsFix, boolean homeSet, int ekfFlags,
        boolean prearmOk, SitlBattery.Reading battery) {

    /** Returns the horizontal speed [m/s]. */
    public double groundSpeed() {
        return Math.hypot(velocity.north(), velocity.east());
    }

    /** Returns the climb rate, positive up [m/s]. */
    public double climbRate() {
        return -velocity.down();
    }
}
