package org.mbcap.sim.sitl;

import io.dronefleet.mavlink.ardupilotmega.EkfStatusFlags;
import io.dronefleet.mavlink.ardupilotmega.EkfStatusReport;
import io.dronefleet.mavlink.common.Attitude;
import io.dronefleet.mavlink.common.BatteryStatus;
import io.dronefleet.mavlink.common.ExtendedSysState;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.GpsFixType;
import io.dronefleet.mavlink.common.GpsRawInt;
import io.dronefleet.mavlink.common.HomePosition;
import io.dronefleet.mavlink.common.LocalPositionNed;
import io.dronefleet.mavlink.common.MavBatteryChargeState;
import io.dronefleet.mavlink.common.MavBatteryFunction;
import io.dronefleet.mavlink.common.MavBatteryType;
import io.dronefleet.mavlink.common.MavLandedState;
import io.dronefleet.mavlink.common.MavSysStatusSensor;
import io.dronefleet.mavlink.common.MissionCurrent;
import io.dronefleet.mavlink.common.MissionState;
import io.dronefleet.mavlink.common.SysStatus;
import io.dronefleet.mavlink.common.SystemTime;
import io.dronefleet.mavlink.common.VfrHud;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import io.dronefleet.mavlink.minimal.MavState;
import io.dronefleet.mavlink.minimal.MavType;
import io.dronefleet.mavlink.util.EnumValue;
import java.math.BigInteger;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * Encodes a {@link VehicleState} as the MAVLink messages ArduCopter sends, in their units
 * (degE7, mm, cm/s, centidegrees; mavlink-notes §1.3). The battery is {@link SitlBattery}'s,
 * in SYS_STATUS and BATTERY_STATUS as ArduPilot fills them for a monitor without cells.
 */
public final class TelemetryMessages {

    /** The sensors SYS_STATUS reports present and healthy: IMU, compass, baro, GPS, the
     *  controllers, motors, RC, AHRS, geofence (mavlink-notes §2.9), battery and pre-arm. */
    private static final int SENSORS = 1 | 2 | 4 | 8 | 32 | 1024 | 2048 | 4096 | 8192 | 16384
            | 32768 | 65536 | (1 << 20) | (1 << 21) | (1 << 25) | (1 << 28);
    private static final int GEOFENCE = 1 << 20;
    /** MAV_SYS_STATUS_PREARM_CHECK: 4.x reports it healthy once the pre-arm checks pass. */
    private static final int PREARM_CHECK = 1 << 28;

    private TelemetryMessages() {
    }

    /** Returns the 1 Hz HEARTBEAT (mavlink-notes §2.1). */
    public static Heartbeat heartbeat(VehicleState s) {
        return Heartbeat.builder().type(MavType.MAV_TYPE_QUADROTOR)
                .autopilot(MavAutopilot.MAV_AUTOPILOT_ARDUPILOTMEGA)
                .baseMode(EnumValue.create(ModeRules.baseMode(s.mode(), s.armed())))
                .customMode(s.mode().customMode())
                .systemStatus(s.landed() ? MavState.MAV_STATE_STANDBY : MavState.MAV_STATE_ACTIVE)
                .mavlinkVersion(3).build();
    }

    /**
     * Returns the message {@code m} for state {@code s} as {@code firmware} sends it, or null
     * when it sends none yet (HOME_POSITION before home is set).
     */
    public static Object encode(StreamedMessage m, VehicleState s, FirmwareProfile firmware) {
        return switch (m) {
            case SYS_STATUS -> sysStatus(s, firmware);
            case BATTERY_STATUS -> batteryStatus(s.battery());
            case SYSTEM_TIME -> SystemTime.builder()
                    .timeUnixUsec(BigInteger.valueOf(s.unixMicros())).timeBootMs(s.timeBootMs())
                    .build();
            case GPS_RAW_INT -> gpsRaw(s);
            case ATTITUDE -> Attitude.builder().timeBootMs(s.timeBootMs()).roll((float) s.roll())
                    .pitch((float) s.pitch()).yaw((float) wrapPi(s.heading())).build();
            case LOCAL_POSITION_NED -> LocalPositionNed.builder().timeBootMs(s.timeBootMs())
                    .x((float) s.local().north()).y((float) s.local().east())
                    .z((float) s.local().down()).vx((float) s.velocity().north())
                    .vy((float) s.velocity().east()).vz((float) s.velocity().down()).build();
            case GLOBAL_POSITION_INT -> globalPosition(s);
            case MISSION_CURRENT -> missionCurrent(s);
            case VFR_HUD -> VfrHud.builder().airspeed((float) s.groundSpeed())
                    .groundspeed((float) s.groundSpeed()).heading(degrees(s.heading()))
                    .throttle(s.throttle()).alt((float) s.position().altitude())
                    .climb((float) s.climbRate()).build();
            case HOME_POSITION -> s.homeSet() ? homePosition(s) : null;
            case EKF_STATUS_REPORT -> EkfStatusReport.builder()
                    .flags(EnumValue.<EkfStatusFlags>create(s.ekfFlags()))
                    .velocityVariance(0.02f).posHorizVariance(0.01f).posVertVariance(0.01f)
                    .compassVariance(0.02f).terrainAltVariance(0).build();
            case EXTENDED_SYS_STATE -> ExtendedSysState.builder()
                    .landedState(s.landed() ? MavLandedState.MAV_LANDED_STATE_ON_GROUND
                            : MavLandedState.MAV_LANDED_STATE_IN_AIR).build();
        };
    }

    /** Returns MISSION_CURRENT, sent in EXTENDED_STATUS and at once on every change. */
    public static MissionCurrent missionCurrent(VehicleState s) {
        return MissionCurrent.builder().seq(s.missionSeq()).total(s.missionTotal())
                .missionState(EnumValue.create(MissionState.class, s.missionState()))
                .missionMode(s.mode() == org.mbcap.copter.FlightMode.AUTO ? 1 : 0).build();
    }

    /** Returns HOME_POSITION (GET_HOME_POSITION, REQUEST_MESSAGE 242). */
    public static HomePosition homePosition(VehicleState s) {
        return HomePosition.builder().latitude(degE7(s.home().latitudeDeg()))
                .longitude(degE7(s.home().longitudeDeg()))
                .altitude((int) Math.round(s.home().altitude() * 1000))
                .x((float) s.homeLocal().north()).y((float) s.homeLocal().east())
                .z((float) s.homeLocal().down()).q(List.of(1f, 0f, 0f, 0f))
                .timeUsec(BigInteger.valueOf(s.unixMicros())).build();
    }

    private static SysStatus sysStatus(VehicleState s, FirmwareProfile firmware) {
        // 3.5.7 has no pre-arm bit (MAV_SYS_STATUS_PREARM_CHECK came with 4.x).
        int present = firmware == FirmwareProfile.ARDUCOPTER_3_5 ? SENSORS & ~PREARM_CHECK
                : SENSORS;
        SitlBattery.Reading b = s.battery();
        int health = s.prearmOk() ? present : present & ~PREARM_CHECK;
        return SysStatus.builder().onboardControlSensorsPresent(EnumValue.create(present))
                .onboardControlSensorsEnabled(EnumValue.<MavSysStatusSensor>create(
                        present & ~GEOFENCE))
                .onboardControlSensorsHealth(EnumValue.create(health)).load(100)
                .voltageBattery((int) Math.round(b.voltage() * 1000))
                .currentBattery((int) Math.round(b.current() * 100))
                .batteryRemaining(b.remaining()).build();
    }

    /**
     * Returns BATTERY_STATUS as ArduPilot sends it for a monitor without cell voltages: the
     * total voltage in the first cell [mV], the others unknown (UINT16_MAX), the temperature
     * unknown (INT16_MAX).
     */
    private static BatteryStatus batteryStatus(SitlBattery.Reading b) {
        List<Integer> cells = new ArrayList<>(Collections.nCopies(10, 0xFFFF));
        cells.set(0, (int) Math.round(b.voltage() * 1000));
        return BatteryStatus.builder().id(0).batteryFunction(MavBatteryFunction
                .MAV_BATTERY_FUNCTION_ALL).type(MavBatteryType.MAV_BATTERY_TYPE_LIPO)
                .temperature(Short.MAX_VALUE).voltages(cells)
                .currentBattery((int) Math.round(b.current() * 100))
                .currentConsumed((int) Math.round(b.consumedMah()))
                .energyConsumed((int) Math.round(b.consumedWh() * 36))
                .batteryRemaining(b.remaining()).timeRemaining(0)
                .chargeState(MavBatteryChargeState.MAV_BATTERY_CHARGE_STATE_OK)
                .voltagesExt(List.of(0, 0, 0, 0)).build();
    }

    private static GpsRawInt gpsRaw(VehicleState s) {
        if (!s.gpsFix()) {
            return GpsRawInt.builder().timeUsec(BigInteger.valueOf(s.unixMicros()))
                    .fixType(GpsFixType.GPS_FIX_TYPE_NO_FIX).lat(0).lon(0).alt(0).eph(9999)
                    .epv(65535).vel(0).cog(0).satellitesVisible(0).build();
        }
        return GpsRawInt.builder().timeUsec(BigInteger.valueOf(s.unixMicros()))
                .fixType(GpsFixType.GPS_FIX_TYPE_3D_FIX).lat(degE7(s.position().latitudeDeg()))
                .lon(degE7(s.position().longitudeDeg()))
                .alt((int) Math.round(s.position().altitude() * 1000)).eph(121).epv(200)
                .vel((int) Math.round(s.groundSpeed() * 100))
                .cog(centidegrees(courseOverGround(s))).satellitesVisible(10)
                .altEllipsoid((int) Math.round(s.position().altitude() * 1000)).build();
    }

    private static GlobalPositionInt globalPosition(VehicleState s) {
        if (!s.gpsFix()) {
            // No position yet: ArduPilot sends its zero location (notes §2.3).
            return GlobalPositionInt.builder().timeBootMs(s.timeBootMs()).lat(0).lon(0).alt(0)
                    .relativeAlt(0).vx(0).vy(0).vz(0).hdg(centidegrees(s.heading())).build();
        }
        return GlobalPositionInt.builder().timeBootMs(s.timeBootMs())
                .lat(degE7(s.position().latitudeDeg())).lon(degE7(s.position().longitudeDeg()))
                .alt((int) Math.round(s.position().altitude() * 1000))
                .relativeAlt((int) Math.round(s.relativeAltitude() * 1000))
                .vx((int) Math.round(s.velocity().north() * 100))
                .vy((int) Math.round(s.velocity().east() * 100))
                .vz((int) Math.round(s.velocity().down() * 100))
                .hdg(centidegrees(s.heading())).build();
    }

    private static double courseOverGround(VehicleState s) {
        double c = Math.atan2(s.velocity().east(), s.velocity().north());
        return c < 0 ? c + 2 * Math.PI : c;
    }

    /** Returns degrees as degE7, the way MAVLink carries latitudes and longitudes. */
    public static int degE7(double deg) {
        return (int) Math.round(deg * 1e7);
    }

    private static int centidegrees(double rad) {
        int c = (int) Math.round(Math.toDegrees(rad) * 100);
        return ((c % 36_000) + 36_000) % 36_000;
    }

    private static int degrees(double rad) {
        int d = (int) Math.round(Math.toDegrees(rad));
        return ((d % 360) + 360) % 360;
    }

    private static double wrapPi(double rad) {
        double r = rad % (2 * Math.PI);
        if (r > Math.PI) {
            r -= 2 * Math.PI;
        } else if (r < -Math.PI) {
            r += 2 * Math.PI;
        }
        return r;
    }
}
