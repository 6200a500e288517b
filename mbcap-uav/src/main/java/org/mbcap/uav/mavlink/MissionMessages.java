package org.mbcap.uav.mavlink;

import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MavFrame;
import io.dronefleet.mavlink.common.MavMissionResult;
import io.dronefleet.mavlink.common.MavMissionType;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.util.EnumValue;

/** Builds and reads the mission-protocol messages (mavlink-notes §2.6). */
final class MissionMessages {

    /** MAV_MISSION_ACCEPTED. */
    static final int ACCEPTED = 0;
    /** MAV_MISSION_INVALID_SEQUENCE: the vehicle wanted another item; it asks again. */
    static final int INVALID_SEQUENCE = 13;

    private MissionMessages() {
    }

    /** Returns {@code item} as a MISSION_ITEM_INT for {@code vehicle}. */
    static MissionItemInt itemInt(VehicleId vehicle, MavMissionItem item) {
        return MissionItemInt.builder()
                .targetSystem(vehicle.systemId())
                .targetComponent(vehicle.componentId())
                .seq(item.seq())
                .frame(EnumValue.create(MavFrame.class, item.frame()))
                .command(EnumValue.create(MavCmd.class, item.command()))
                .current(0)
                .autocontinue(item.autocontinue() ? 1 : 0)
                .param1(item.param1()).param2(item.param2())
                .param3(item.param3()).param4(item.param4())
                .x(item.x()).y(item.y()).z(item.z())
                .missionType(MavMissionType.MAV_MISSION_TYPE_MISSION)
                .build();
    }

    /** Returns the values of a received MISSION_ITEM_INT. */
    static MavMissionItem fromItemInt(MissionItemInt m) {
        return new MavMissionItem(m.seq(), m.frame().value(), m.command().value(), m.param1(),
                m.param2(), m.param3(), m.param4(), m.x(), m.y(), m.z(), m.autocontinue() != 0);
    }

    /** Returns a MISSION_ACK with result {@code type}. */
    static MissionAck ack(VehicleId vehicle, int type) {
        return MissionAck.builder()
                .targetSystem(vehicle.systemId())
                .targetComponent(vehicle.componentId())
                .type(EnumValue.create(MavMissionResult.class, type))
                .missionType(MavMissionType.MAV_MISSION_TYPE_MISSION)
                .build();
    }

    /** Tells whether a mission message is about the flight plan (not fence or rally points). */
    static boolean isMission(EnumValue<MavMissionType> type) {
        return type == null || type.value() == 0;
    }

    /** Names a MAV_MISSION_RESULT for messages. */
    static String resultName(int type) {
        for (MavMissionResult r : MavMissionResult.values()) {
            if (EnumValue.of(r).value() == type) {
                return r.name();
            }
        }
        return "MAV_MISSION_RESULT " + type;
    }
}
