/**
 * The deployment jar: {@link org.mbcap.uav.UavMain} flies one mission on a real UAV, a
 * Raspberry Pi wired to the flight controller, with the same protocol nodes as the simulator
 * (core {@code UavNode} on {@code ThreadedRunner}), real UDP broadcast beacons, the UAV id from
 * the MAC address and logs synced every second (docs/deploy-raspberry-pi.md).
 */
package org.mbcap.uav;
