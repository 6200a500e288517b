package org.mbcap.sim.sitl;

import io.dronefleet.mavlink.common.MavMissionResult;
import io.dronefleet.mavlink.common.MavMissionType;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionItem;
import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.util.EnumValue;

/** Builds the mission protocol's replies. */
final class MissionMessages {

    private MissionMessages() {
    }

    /** Returns MISSION_ACK to {@code to}. */
    static MissionAck ack(Sender to, MavMissionResult result, int missionType) {
        return MissionAck.builder().targetSystem(to.systemId()).targetComponent(to.componentId())
                .type(result).missionType(EnumValue.create(MavMissionType.class, missionType))
                .build();
    }

    /**
     * Returns the MISSION_ITEM (float latitude and longitude) version of {@code i}, the answer to
     * the older MISSION_REQUEST ({@code convert_MISSION_ITEM_INT_to_MISSION_ITEM}).
     */
    static MissionItem asFloatItem(MissionItemInt i) {
        return MissionItem.builder().targetSystem(i.targetSystem())
                .targetComponent(i.targetComponent()).seq(i.seq()).frame(i.frame())
                .command(i.command()).current(i.current()).autocontinue(i.autocontinue())
                .param1(i.param1()).param2(i.param2()).param3(i.param3()).param4(i.param4())
                .x(MissionItemCodec.toFloatDegrees(i.x()))
                .y(MissionItemCodec.toFloatDegrees(i.y())).z(i.z())
                .missionType(i.missionType()).build();
    }
}
