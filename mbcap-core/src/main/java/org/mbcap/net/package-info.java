/**
 * How beacons travel: the {@link org.mbcap.net.Radio} and {@link
 * org.mbcap.net.DatagramSource} interfaces, and {@link org.mbcap.net.UdpBroadcastRadio}, the
 * real UDP broadcast of a deployed UAV (paper §4.1: IEEE 802.11a in ad-hoc mode).
 */
package org.mbcap.net;
