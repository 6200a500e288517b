package org.mbcap.uav.mavlink;

/**
 * One decoded MAVLink message: who sent it and its io.dronefleet payload ({@code Heartbeat},
 * {@code GlobalPositionInt}, ...), to dispatch with {@code instanceof} (mavlink-notes §1.2).
 *
 * @param systemId the sender's system id
 * @param componentId the sender's component id
 * @param mavlink2 whether it came as a MAVLink 2 frame
 * @param payload the decoded message
 */
public record InboundMessage(int systemId, int componentId, boolean mavlink2, Object payload) {
}
