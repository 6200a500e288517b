package org.mbcap.uav.mavlink;

/**
 * One item as MISSION_ITEM_INT carries it (mavlink-notes §1.3): the values uploaded and
 * downloaded, so an upload can be compared with what the flight controller holds.
 *
 * @param seq the item's index; 0 is home on ArduPilot (notes §2.6)
 * @param frame MAV_FRAME
 * @param command MAV_CMD
 * @param param1 param1
 * @param param2 param2
 * @param param3 param3
 * @param param4 param4
 * @param x latitude [degE7]
 * @param y longitude [degE7]
 * @param z altitude [m], in the frame's reference
 * @param autocontinue whether the autopilot goes on to the next item by itself
 */
public record MavMissionItem(int seq, int frame, int command, float param1, float param2,
        float param3, float param4, int x, int y, float z, boolean autocontinue) {

    /** Returns the same item with index {@code newSeq}. */
    public MavMissionItem withSeq(int newSeq) {
        return new MavMissionItem(newSeq, frame, command, param1, param2, param3, param4, x, y,
                z, autocontinue);
    }
}
