package org.mbcap.uav.mavlink;

/**
 * Counters of a {@link MavlinkCopter}, for logs and tests.
 *
 * @param link what the link carried and dropped
 * @param heartbeats heartbeats heard from the flight controller
 * @param linkLosses times the link was declared lost
 * @param reopens times a silent link was closed and opened again
 * @param modeRetries mode requests sent again for want of a confirming heartbeat
 * @param commandResends COMMAND_LONGs sent again for want of an ACK
 * @param streamRequests times the telemetry streams were (re)requested
 * @param badPositions positions dropped because the run's UTM zone cannot hold them
 * @param reboots times the flight controller's clock (SYSTEM_TIME) started again
 */
public record CopterStats(LinkStats link, long heartbeats, long linkLosses, long reopens,
        long modeRetries, long commandResends, long streamRequests, long badPositions,
        long reboots) {
}
