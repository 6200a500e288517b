package org.mbcap.sim.sitl;

import java.util.Optional;

/**
 * The telemetry messages a virtual copter streams on request, with the REQUEST_DATA_STREAM
 * group ArduCopter 4.7 puts each in (mavlink-notes §2.3). Groups without any of these
 * (RAW_SENSORS, RC_CHANNELS) are accepted and send nothing.
 */
public enum StreamedMessage {
    /** SYS_STATUS, in EXTENDED_STATUS. */
    SYS_STATUS(1, 2),
    /** SYSTEM_TIME, in EXTRA3. */
    SYSTEM_TIME(2, 12),
    /** GPS_RAW_INT, in EXTENDED_STATUS. */
    GPS_RAW_INT(24, 2),
    /** ATTITUDE, in EXTRA1. */
    ATTITUDE(30, 10),
    /** LOCAL_POSITION_NED, in POSITION. */
    LOCAL_POSITION_NED(32, 6),
    /** GLOBAL_POSITION_INT, in POSITION. */
    GLOBAL_POSITION_INT(33, 6),
    /** MISSION_CURRENT, in EXTENDED_STATUS (and sent at once on every change). */
    MISSION_CURRENT(42, 2),
    /** VFR_HUD, in EXTRA2. */
    VFR_HUD(74, 11),
    /** EKF_STATUS_REPORT (ardupilotmega), in EXTRA3. */
    EKF_STATUS_REPORT(193, 12),
    /** BATTERY_STATUS, in EXTRA3. */
    BATTERY_STATUS(147, 12),
    /** HOME_POSITION, in no group: SET_MESSAGE_INTERVAL or REQUEST_MESSAGE only. */
    HOME_POSITION(242, -1),
    /** EXTENDED_SYS_STATE (landed state), in no group. */
    EXTENDED_SYS_STATE(245, -1);

    private final int messageId;
    private final int group;

    StreamedMessage(int messageId, int group) {
        this.messageId = messageId;
        this.group = group;
    }

    /** Returns the MAVLink message id. */
    public int messageId() {
        return messageId;
    }

    /** Tells whether REQUEST_DATA_STREAM {@code streamId} covers this message (0 = ALL). */
    public boolean inStream(int streamId) {
        return group > 0 && (streamId == 0 || streamId == group);
    }

    /** Returns the message with MAVLink id {@code id}, if it is one of these. */
    public static Optional<StreamedMessage> byId(long id) {
        for (StreamedMessage m : values()) {
            if (m.messageId == id) {
                return Optional.of(m);
            }
        }
        return Optional.empty();
    }
}
