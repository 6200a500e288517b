package org.mbcap.sim.sitl;

import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.stream.Collectors;

/**
 * How the virtual copter's flight controller behaves where ArduCopter versions differ, as
 * measured on real SITLs of ArduCopter 3.5.7 (the paper's) and 4.7 (arducopter-measured.md
 * §7-8) and read in ArduPilot's source: its start-up ({@link BootTimeline}), and what it
 * answers on the link. The physics is not here (the simulator's copter profiles).
 *
 * <p>Selected by name, {@code arducopter-3.5} (the default) or {@code arducopter-4}, with
 * {@code mbcap-sim sitl --vehicle} and {@code run --via-mavlink --vehicle}.
 */
public enum FirmwareProfile {

    /**
     * ArduCopter 3.5.7: first heartbeat 1.7 s after the connect, silence after the third
     * (3.7 s: measured 4.6 s after the spawn) until 3.2 s after it,
     * fix at 8.4 s, home at 18.5 s, EKF using GPS at 40.1 s, an absolute position in
     * EKF_STATUS_REPORT at 40.5 s, armable at 40.85 s; MAVLink1 out;
     * SET_MODE acknowledged (COMMAND_ACK command 11) and shown in the next 1 Hz heartbeat;
     * MAV_CMD_DO_SET_MODE, SET/GET_MESSAGE_INTERVAL and REQUEST_MESSAGE UNSUPPORTED (only
     * REQUEST_DATA_STREAM starts streams); DO_CHANGE_SPEED taken in any mode, and kept
     * (AC_WPNav::set_speed_xy writes WPNAV_SPEED in RAM).
     */
    ARDUCOPTER_3_5("arducopter-3.5", new BootTimeline(1.71, 3.80, 3.12, 5.0, 8.35, 18.51,
            40.11, 40.5, 40.85, List.of(
                    new BootTimeline.Refusal(0, List.of("PreArm: Waiting for Nav Checks",
                            "PreArm: gyros still settling")),
                    new BootTimeline.Refusal(5.0, List.of("PreArm: Waiting for Nav Checks")),
                    new BootTimeline.Refusal(8.35, List.of("PreArm: EKF starting GPS checks")),
                    new BootTimeline.Refusal(20.0, List.of("PreArm: Need 3D Fix")))),
            true, true, false, false, false, true,
            List.of("APM:Copter V3.5.7 (b11c6af3)", "Frame: QUAD"),
            "EKF2 IMU%d Origin set to GPS", "EKF2 IMU%d is using GPS",
            (3L << 24) | (5L << 16) | (7L << 8) | 255L),

    /**
     * ArduCopter 4.x (4.7 measured): first heartbeat 1.0 s after the connect, no gap, fix at
     * 10.0 s, home at 19.9 s, EKF using GPS at 41.3 s, armable at 42.3 s; MAVLink2; a
     * HEARTBEAT at once on a mode change and no COMMAND_ACK for SET_MODE; DO_SET_MODE and
     * message intervals honoured; DO_CHANGE_SPEED only in AUTO, GUIDED and RTL, and AUTO
     * starts again at WPNAV_SPEED (ModeAuto::init).
     */
    ARDUCOPTER_4("arducopter-4", new BootTimeline(1.01, 0, 0, 3.0, 10.02, 19.93, 41.33,
            41.7, 42.31, List.of(
                    new BootTimeline.Refusal(0, List.of("PreArm: GPS 1: Bad fix")),
                    new BootTimeline.Refusal(10.02, List.of("PreArm: AHRS: waiting for home")),
                    new BootTimeline.Refusal(19.93, List.of(
                            "PreArm: Need Position Estimate")))),
            false, false, true, true, true, false,
            List.of("ArduCopter V4.5.7 (mbcap-sim sitl)", "Frame: QUAD/X"),
            "EKF3 IMU%d origin set", "EKF3 IMU%d is using GPS",
            VehicleIdentity.FLIGHT_SW_VERSION);

    /** What an autopilot made unable to arm ({@code --unarmable}) says, as 3.5.7 does. */
    public static final String UNARMABLE_TEXT = "PreArm: Compass not calibrated";

    private final String id;
    private final BootTimeline boot;
    private final boolean mavlink1;
    private final boolean acksSetMode;
    private final boolean heartbeatOnModeChange;
    private final boolean doSetMode;
    private final boolean messageIntervals;
    private final boolean speedInAnyMode;
    private final List<String> banner;
    private final String originText;
    private final String usingGpsText;
    private final long flightSwVersion;

    FirmwareProfile(String id, BootTimeline boot, boolean mavlink1, boolean acksSetMode,
            boolean heartbeatOnModeChange, boolean doSetMode, boolean messageIntervals,
            boolean speedInAnyMode, List<String> banner, String originText,
            String usingGpsText, long flightSwVersion) {
        this.id = id;
        this.boot = boot;
        this.mavlink1 = mavlink1;
        this.acksSetMode = acksSetMode;
        this.heartbeatOnModeChange = heartbeatOnModeChange;
        this.doSetMode = doSetMode;
        this.messageIntervals = messageIntervals;
        this.speedInAnyMode = speedInAnyMode;
        this.banner = banner;
        this.originText = originText;
        this.usingGpsText = usingGpsText;
        this.flightSwVersion = flightSwVersion;
    }

    /** Returns the name the command lines use: arducopter-3.5 or arducopter-4. */
    public String id() {
        return id;
    }

    /** Returns the measured start-up. */
    public BootTimeline boot() {
        return boot;
    }

    /** Tells whether it writes MAVLink1 frames (3.5.7 on SERIAL0). */
    public boolean mavlink1() {
        return mavlink1;
    }

    /**
     * Tells whether it answers MAVLink FTP (FILE_TRANSFER_PROTOCOL): ArduPilot's FTP server
     * came with 4.0, so 3.5.7 stays silent and a ground station falls back on its timeout.
     */
    public boolean mavlinkFtp() {
        return this != ARDUCOPTER_3_5;
    }

    /** Tells whether a long STATUSTEXT goes out in chunks (id, chunk_seq: MAVLink2 only). */
    public boolean chunkedStatusText() {
        return !mavlink1;
    }

    /** Tells whether SET_MODE gets a COMMAND_ACK (command 11). */
    public boolean acksSetMode() {
        return acksSetMode;
    }

    /** Tells whether a mode change sends a HEARTBEAT at once. */
    public boolean heartbeatOnModeChange() {
        return heartbeatOnModeChange;
    }

    /** Tells whether MAV_CMD_DO_SET_MODE works (else UNSUPPORTED). */
    public boolean doSetMode() {
        return doSetMode;
    }

    /** Tells whether SET/GET_MESSAGE_INTERVAL and REQUEST_MESSAGE work (else UNSUPPORTED). */
    public boolean messageIntervals() {
        return messageIntervals;
    }

    /**
     * Tells whether DO_CHANGE_SPEED is taken in any mode and kept (3.5.7), rather than only in
     * AUTO, GUIDED and RTL with AUTO starting again at WPNAV_SPEED (4.x).
     */
    public boolean speedInAnyMode() {
        return speedInAnyMode;
    }

    /** Returns the texts it prints when a link first hears it. */
    public List<String> banner() {
        return banner;
    }

    /** Returns the STATUSTEXT once the EKF origin (home) is set, for IMU {@code imu}. */
    public String originText(int imu) {
        return String.format(Locale.ROOT, originText, imu);
    }

    /** Returns the STATUSTEXT once the EKF uses GPS, for IMU {@code imu}. */
    public String usingGpsText(int imu) {
        return String.format(Locale.ROOT, usingGpsText, imu);
    }

    /** Returns AUTOPILOT_VERSION.flight_sw_version. */
    public long flightSwVersion() {
        return flightSwVersion;
    }

    /** The default: the paper's autopilot. */
    public static FirmwareProfile defaults() {
        return ARDUCOPTER_3_5;
    }

    /**
     * Returns the profile called {@code name}.
     *
     * @throws IllegalArgumentException naming the known ones
     */
    public static FirmwareProfile byName(String name) {
        for (FirmwareProfile p : values()) {
            if (p.id.equalsIgnoreCase(name.trim())) {
                return p;
            }
        }
        throw new IllegalArgumentException("--vehicle '" + name + "': known vehicles are "
                + Arrays.stream(values()).map(FirmwareProfile::id)
                        .collect(Collectors.joining(", ")));
    }
}
