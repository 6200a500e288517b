/**
 * Ground stations (QGroundControl, MAVProxy) shown a UAV or a whole fleet live over UDP, with
 * MBCAP's neighbours as ADSB_VEHICLE and its state changes as STATUSTEXT, and the telemetry
 * logs ({@code .tlog}) of the same links (issue 22).
 */
package org.mbcap.uav.mavlink.gcs;
