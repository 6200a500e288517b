package org.mbcap.uav.mavlink.gcs;

import io.dronefleet.mavlink.common.AdsbAltitudeType;
import io.dronefleet.mavlink.common.AdsbEmitterType;
import io.dronefleet.mavlink.common.AdsbFlags;
import io.dronefleet.mavlink.common.AdsbVehicle;
import io.dronefleet.mavlink.common.Attitude;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.GpsFixType;
import io.dronefleet.mavlink.common.GpsRawInt;
import io.dronefleet.mavlink.common.MavSeverity;
import io.dronefleet.mavlink.common.Statustext;
import io.dronefleet.mavlink.common.VfrHud;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import io.dronefleet.mavlink.minimal.MavState;
import io.dronefleet.mavlink.minimal.MavType;
import io.dronefleet.mavlink.util.EnumValue;
import java.math.BigInteger;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.protocol.ProtocolEvent;

/**
 * What a ground station is shown of MBCAP: a neighbour's beacon as ADSB_VEHICLE (so
 * QGroundControl and MAVProxy's adsb module draw the traffic), a protocol state change as
 * STATUSTEXT, and, for a simulated copter that has no autopilot, the telemetry ArduCopter
 * would stream (HEARTBEAT, GPS_RAW_INT, GLOBAL_POSITION_INT, ATTITUDE, VFR_HUD).
 */
public final class GcsMessages {

    /** MAV_COMP_ID_ONBOARD_COMPUTER: MBCAP's own messages come from the companion computer. */
    public static final int COMPANION_COMPONENT = 191;
    /** MAV_COMP_ID_AUTOPILOT1: a simulated copter's telemetry. */
    public static final int AUTOPILOT_COMPONENT = 1;
    /** STATUSTEXT's text field, MAVLink1 and unchunked. */
    static final int TEXT_LENGTH = 50;

    private GcsMessages() {
    }

    /** Returns the text a ground station shows for {@code c} ("MBCAP: stand still, ..."). */
    public static String text(ProtocolEvent.StateChanged c) {
        long o = c.otherId();
        String with = o >= 0 ? Long.toString(o) : null;
        String t = switch (c.to()) {
            case NORMAL -> with == null ? "MBCAP: normal, mission resumed"
                    : "MBCAP: normal, done with UAV " + with;
            case STAND_STILL -> with == null ? "MBCAP: stand still"
                    : "MBCAP: stand still, risk with UAV " + with;
            case MOVING_ASIDE -> with == null ? "MBCAP: moving aside"
                    : "MBCAP: moving aside for UAV " + with;
            case GO_ON_PLEASE -> with == null ? "MBCAP: go on, please"
                    : "MBCAP: go on, please, UAV " + with;
            case OVERTAKING -> with == null ? "MBCAP: overtaking" : "MBCAP: overtaking UAV " + with;
            case EMERGENCY_LAND -> with == null ? "MBCAP: emergency land"
                    : "MBCAP: emergency land, deadlock with UAV " + with;
        };
        return t.length() > TEXT_LENGTH ? t.substring(0, TEXT_LENGTH) : t;
    }

    /** Returns STATUSTEXT for {@code c}: a warning on a risk, critical for an emergency. */
    public static Statustext statusText(ProtocolEvent.StateChanged c) {
        MavSeverity severity = c.to() == ProtocolState.EMERGENCY_LAND
                ? MavSeverity.MAV_SEVERITY_CRITICAL : c.to() == ProtocolState.STAND_STILL
                ? MavSeverity.MAV_SEVERITY_WARNING : c.to() == ProtocolState.NORMAL
                ? MavSeverity.MAV_SEVERITY_INFO : MavSeverity.MAV_SEVERITY_NOTICE;
        return Statustext.builder().severity(severity).text(text(c)).build();
    }

    /** Returns the callsign of UAV {@code id}: "UAV3", or a MAC id's last 8 hex digits. */
    public static String callsign(long id) {
        return id >= 0 && id < 100_000 ? "UAV" + id
                : String.format(Locale.ROOT, "%08X", id & 0xFFFF_FFFFL);
    }

    /**
     * Returns ADSB_VEHICLE for {@code beacon}, its current position (point 0) at {@code at}
     * (altitude above mean sea level); heading from its first two points, when they differ.
     *
     * @param sinceHeardSeconds time since the beacon arrived [s]
     */
    public static AdsbVehicle adsb(Beacon beacon, GeoPoint at, double sinceHeardSeconds) {
        List<AdsbFlags> flags = new ArrayList<>(List.of(AdsbFlags.ADSB_FLAGS_VALID_COORDS,
                AdsbFlags.ADSB_FLAGS_VALID_ALTITUDE, AdsbFlags.ADSB_FLAGS_VALID_VELOCITY,
                AdsbFlags.ADSB_FLAGS_VALID_CALLSIGN));
        int heading = 0;
        List<UtmPoint> p = beacon.points();
        if (p.size() > 1 && p.get(0).distance2d(p.get(1)) > 0.05) {
            double h = Math.toDegrees(Math.atan2(p.get(1).x() - p.get(0).x(),
                    p.get(1).y() - p.get(0).y()));
            heading = (int) Math.round((h + 360) % 360 * 100) % 36_000;
            flags.add(AdsbFlags.ADSB_FLAGS_VALID_HEADING);
        }
        return AdsbVehicle.builder().icaoAddress(beacon.senderId() & 0xFFFF_FFFFL)
                .lat(degE7(at.latitudeDeg())).lon(degE7(at.longitudeDeg()))
                .altitudeType(AdsbAltitudeType.ADSB_ALTITUDE_TYPE_GEOMETRIC)
                .altitude((int) Math.round(at.altitude() * 1000)).heading(heading)
                .horVelocity((int) Math.min(65_535, Math.round(beacon.speed() * 100)))
                .verVelocity(0).callsign(callsign(beacon.senderId()))
                .emitterType(AdsbEmitterType.ADSB_EMITTER_TYPE_UAV)
                .tslc((int) Math.min(255, Math.max(0, Math.round(sinceHeardSeconds))))
                .flags(EnumValue.create(new ArrayList<Enum>(flags))).squawk(0).build();
    }

    /**
     * Returns what ArduCopter streams for {@code t}: HEARTBEAT (when {@code heartbeat}),
     * GPS_RAW_INT, GLOBAL_POSITION_INT, ATTITUDE and VFR_HUD.
     *
     * @param at the position, altitude above mean sea level
     * @param relativeAltitude the altitude above home [m]
     * @param bootMillis the copter's time since boot [ms]
     */
    public static List<Object> telemetry(Telemetry t, GeoPoint at, double relativeAltitude,
            long bootMillis, boolean heartbeat) {
        List<Object> out = new ArrayList<>();
        if (heartbeat) {
            out.add(heartbeat(t.mode(), t.armed()));
        }
        int lat = degE7(at.latitudeDeg());
        int lon = degE7(at.longitudeDeg());
        int altMm = (int) Math.round(at.altitude() * 1000);
        double headingDeg = (Math.toDegrees(t.heading()) % 360 + 360) % 360;
        double vn = t.groundSpeed() * Math.cos(t.heading());
        double ve = t.groundSpeed() * Math.sin(t.heading());
        out.add(GpsRawInt.builder().timeUsec(BigInteger.valueOf(bootMillis * 1000))
                .fixType(GpsFixType.GPS_FIX_TYPE_3D_FIX).lat(lat).lon(lon).alt(altMm).eph(70)
                .epv(120).vel((int) Math.round(t.groundSpeed() * 100))
                .cog((int) Math.round(headingDeg * 100) % 36_000).satellitesVisible(10).build());
        out.add(GlobalPositionInt.builder().timeBootMs(bootMillis).lat(lat).lon(lon).alt(altMm)
                .relativeAlt((int) Math.round(relativeAltitude * 1000))
                .vx((int) Math.round(vn * 100)).vy((int) Math.round(ve * 100))
                .vz((int) Math.round(-t.verticalSpeed() * 100))
                .hdg((int) Math.round(headingDeg * 100) % 36_000).build());
        double yaw = Math.atan2(Math.sin(t.heading()), Math.cos(t.heading()));
        out.add(Attitude.builder().timeBootMs(bootMillis).roll(0).pitch(0).yaw((float) yaw)
                .build());
        out.add(VfrHud.builder().airspeed((float) t.groundSpeed())
                .groundspeed((float) t.groundSpeed()).heading((int) Math.round(headingDeg) % 360)
                .throttle(t.armed() ? 50 : 0).alt((float) at.altitude())
                .climb((float) t.verticalSpeed()).build());
        return out;
    }

    /** Returns ArduCopter's HEARTBEAT in {@code mode}: base mode 89, or 217 when armed. */
    public static Heartbeat heartbeat(FlightMode mode, boolean armed) {
        return Heartbeat.builder().type(MavType.MAV_TYPE_QUADROTOR)
                .autopilot(MavAutopilot.MAV_AUTOPILOT_ARDUPILOTMEGA)
                .baseMode(EnumValue.create(armed ? 217 : 89))
                .customMode(mode == FlightMode.UNKNOWN ? 0 : mode.customMode())
                .systemStatus(armed ? MavState.MAV_STATE_ACTIVE : MavState.MAV_STATE_STANDBY)
                .mavlinkVersion(3).build();
    }

    private static int degE7(double deg) {
        return (int) Math.round(deg * 1e7);
    }
}
