package org.mbcap.sim.sitl;

import io.dronefleet.mavlink.common.CommandAck;
import io.dronefleet.mavlink.common.CommandInt;
import io.dronefleet.mavlink.common.CommandLong;
import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MavResult;
import io.dronefleet.mavlink.common.MavSeverity;
import io.dronefleet.mavlink.common.MessageInterval;
import io.dronefleet.mavlink.util.EnumValue;
import java.util.Optional;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;

/**
 * Answers COMMAND_LONG and COMMAND_INT for one link with a COMMAND_ACK, as ArduCopter does
 * (mavlink-notes §2.4): arm and disarm (force values 2989 and 21196), take-off, mission start,
 * mode changes (DO_SET_MODE, and RTL, LAND, LOITER_UNLIM as commands), speed change, set
 * current item, reposition, yaw, message intervals and one-off messages (HOME_POSITION,
 * AUTOPILOT_VERSION, the streamed ones). Anything else is UNSUPPORTED. Commands that send a
 * message send it before the ACK, as ArduPilot queues it.
 *
 * <p>As the copter's firmware ({@link FirmwareProfile}) does: ArduCopter 3.5.7 has no
 * DO_SET_MODE, SET/GET_MESSAGE_INTERVAL or REQUEST_MESSAGE (UNSUPPORTED); both FAIL
 * GET_HOME_POSITION until home is set (arducopter-measured.md §8).
 */
final class CommandHandler {

    /** param2 of ARM_DISARM that forces arming (skips the arming checks). */
    static final float FORCE_ARM = 2989;
    /** param2 of ARM_DISARM that forces arming or disarming, even in flight. */
    static final float FORCE_ARM_DISARM = 21196;

    private final SitlCopter copter;
    private final StreamScheduler streams;
    private final Link link;

    CommandHandler(SitlCopter copter, StreamScheduler streams, Link link) {
        this.copter = copter;
        this.streams = streams;
        this.link = link;
    }

    /** Handles COMMAND_LONG from {@code from} at vehicle time {@code now}. */
    CommandAck handle(Sender from, CommandLong c, long now) {
        int cmd = c.command() == null ? -1 : c.command().value();
        MavResult r = switch (cmd) {
            case 192 -> MavResult.MAV_RESULT_UNSUPPORTED;  // DO_REPOSITION: COMMAND_INT only
            default -> common(cmd, c.param1(), c.param2(), c.param3(), c.param4(), c.param7(),
                    now);
        };
        return ack(from, cmd, r);
    }

    /** Handles COMMAND_INT from {@code from} at vehicle time {@code now}. */
    CommandAck handle(Sender from, CommandInt c, long now) {
        int cmd = c.command() == null ? -1 : c.command().value();
        int frame = c.frame() == null ? 0 : c.frame().value();
        MavResult r = switch (cmd) {
            case 22 -> frame == 3 ? common(cmd, c.param1(), c.param2(), c.param3(), c.param4(),
                    c.z(), now) : MavResult.MAV_RESULT_DENIED;
            case 192 -> reposition(c, frame);
            default -> common(cmd, c.param1(), c.param2(), c.param3(), c.param4(), c.z(), now);
        };
        return ack(from, cmd, r);
    }

    private MavResult common(int cmd, float p1, float p2, float p3, float p4, float p7,
            long now) {
        FirmwareProfile firmware = copter.firmware();
        if ((cmd == 176 && !firmware.doSetMode())
                || ((cmd == 510 || cmd == 511 || cmd == 512) && !firmware.messageIntervals())) {
            return MavResult.MAV_RESULT_UNSUPPORTED;
        }
        return switch (cmd) {
            case 400 -> armDisarm(p1, p2);
            case 22 -> copter.takeoff(p7);                                  // NAV_TAKEOFF
            case 300 -> copter.missionStart(p1, p2);                        // MISSION_START
            case 176 -> ((int) p1 & ModeRules.CUSTOM_MODE_ENABLED) != 0     // DO_SET_MODE
                    ? copter.setMode((long) p2) : MavResult.MAV_RESULT_UNSUPPORTED;
            case 20 -> copter.setMode(FlightMode.RTL.customMode());         // RETURN_TO_LAUNCH
            case 21 -> copter.setMode(FlightMode.LAND.customMode());        // NAV_LAND
            case 17 -> copter.setMode(FlightMode.LOITER.customMode());      // NAV_LOITER_UNLIM
            case 178 -> copter.changeSpeed(p1, p2);                         // DO_CHANGE_SPEED
            case 224 -> copter.setCurrent((int) p1) ? MavResult.MAV_RESULT_ACCEPTED
                    : MavResult.MAV_RESULT_DENIED;                          // DO_SET_MISSION_CUR.
            case 115 -> copter.yaw(p1, p3, p4 != 0);                       // CONDITION_YAW
            case 511 -> setInterval((long) p1, (long) p2, now);             // SET_MESSAGE_INTERVAL
            case 510 -> getInterval((long) p1);                             // GET_MESSAGE_INTERVAL
            case 512 -> requestMessage((long) p1);                          // REQUEST_MESSAGE
            case 410 -> copter.homeSet()                                    // GET_HOME_POSITION
                    ? requestMessage(StreamedMessage.HOME_POSITION.messageId())
                    : MavResult.MAV_RESULT_FAILED;
            case 520 -> requestMessage(148);                    // REQUEST_AUTOPILOT_CAPABILITIES
            default -> MavResult.MAV_RESULT_UNSUPPORTED;
        };
    }

    private MavResult armDisarm(float p1, float p2) {
        if (p1 == 1) {
            return copter.arm();
        }
        if (p1 == 0) {
            return copter.disarm(p2 == FORCE_ARM_DISARM);
        }
        return MavResult.MAV_RESULT_UNSUPPORTED;
    }

    private MavResult setInterval(long messageId, long intervalMicros, long now) {
        Optional<StreamedMessage> m = StreamedMessage.byId(messageId);
        if (m.isEmpty()) {
            link.send(StatusText.of(MavSeverity.MAV_SEVERITY_INFO,
                    "No ap_message for mavlink id (" + messageId + ")"));
            return MavResult.MAV_RESULT_DENIED;
        }
        streams.setInterval(m.get(), intervalMicros, now);
        return MavResult.MAV_RESULT_ACCEPTED;
    }

    private MavResult getInterval(long messageId) {
        Optional<StreamedMessage> m = StreamedMessage.byId(messageId);
        if (m.isEmpty()) {
            return MavResult.MAV_RESULT_DENIED;
        }
        link.send(MessageInterval.builder().messageId((int) messageId)
                .intervalUs((int) streams.intervalMicros(m.get())).build());
        return MavResult.MAV_RESULT_ACCEPTED;
    }

    private MavResult requestMessage(long messageId) {
        if (messageId == 148) {
            link.send(VehicleIdentity.autopilotVersion(copter.systemId(), copter.firmware()));
            return MavResult.MAV_RESULT_ACCEPTED;
        }
        if (messageId == 0) {
            link.send(TelemetryMessages.heartbeat(copter.state()));
            return MavResult.MAV_RESULT_ACCEPTED;
        }
        Optional<StreamedMessage> m = StreamedMessage.byId(messageId);
        if (m.isEmpty()) {
            return MavResult.MAV_RESULT_FAILED;
        }
        Object message = TelemetryMessages.encode(m.get(), copter.state(), copter.firmware());
        if (message != null) {
            link.send(message);  // no HOME_POSITION before home is set: ACCEPTED all the same
        }
        return MavResult.MAV_RESULT_ACCEPTED;
    }

    /**
     * MAV_CMD_DO_REPOSITION: param2 bit 0 switches to GUIDED first; otherwise it is DENIED
     * outside GUIDED; x, y, z give the target in the command's frame.
     */
    private MavResult reposition(CommandInt c, int frame) {
        if (((int) c.param2() & 1) != 0 && copter.mode() != FlightMode.GUIDED
                && copter.setMode(FlightMode.GUIDED.customMode())
                != MavResult.MAV_RESULT_ACCEPTED) {
            return MavResult.MAV_RESULT_FAILED;
        }
        if (copter.mode() != FlightMode.GUIDED) {
            return MavResult.MAV_RESULT_DENIED;
        }
        double z;
        switch (frame) {
            case 0, 5 -> z = copter.planeZOfAbsolute(c.z());
            case 3, 6, 10, 11 -> z = copter.planeZOfRelative(c.z());
            default -> {
                return MavResult.MAV_RESULT_DENIED;
            }
        }
        if (Math.abs((long) c.x()) > 900_000_000L || Math.abs((long) c.y()) > 1_800_000_000L) {
            return MavResult.MAV_RESULT_DENIED;
        }
        UtmPoint xy = c.x() == 0 && c.y() == 0 ? copter.truePosition()
                : copter.geoFrame().toPlane(new GeoPoint(c.x() * 1e-7, c.y() * 1e-7, 0));
        copter.guidedPosition(new UtmPoint(xy.x(), xy.y(), z));
        return MavResult.MAV_RESULT_ACCEPTED;
    }

    static CommandAck ack(Sender to, int command, MavResult result) {
        return CommandAck.builder().command(EnumValue.create(MavCmd.class, command))
                .result(result).targetSystem(to.systemId()).targetComponent(to.componentId())
                .build();
    }
}
