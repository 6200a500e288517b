package org.mbcap.uav.mavlink;

/**
 * How a mission upload went.
 *
 * @param items items uploaded, home included
 * @param plainRequests MISSION_REQUESTs answered (what ArduPilot sends, mavlink-notes §2.6)
 * @param intRequests MISSION_REQUEST_INTs answered
 * @param countSends MISSION_COUNTs sent (more than 1 when the first went unanswered)
 * @param seconds from the first MISSION_COUNT to the MISSION_ACK [s]
 */
public record UploadReport(int items, int plainRequests, int intRequests, int countSends,
        double seconds) {
}
