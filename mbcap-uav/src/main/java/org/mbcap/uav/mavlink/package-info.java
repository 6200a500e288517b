/**
 * The MAVLink flight-controller driver: {@link org.mbcap.uav.mavlink.MavlinkCopter}
 * implements the protocol's {@code Copter} over a {@link org.mbcap.uav.mavlink.MavlinkLink}
 * (serial through jSerialComm, TCP or UDP), following how ArduCopter really answers
 * (docs/mavlink-notes.md: telemetry only when requested, MISSION_REQUEST for uploads, modes
 * confirmed by the heartbeat). io.dronefleet.mavlink encodes and decodes the messages.
 */
package org.mbcap.uav.mavlink;
