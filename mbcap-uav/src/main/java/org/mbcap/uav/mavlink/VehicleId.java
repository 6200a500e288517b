package org.mbcap.uav.mavlink;

/**
 * The flight controller's MAVLink address, learned from its heartbeat (ArduPilot: sysid
 * SYSID_THISMAV, compid 1; mavlink-notes §2.1).
 */
record VehicleId(int systemId, int componentId) {
}
