package org.mbcap.uav.mavlink;

/**
 * What a MAVLink link has carried and dropped so far. Malformed input is never fatal: it is
 * counted here and the reader goes on with the next byte.
 *
 * @param bytesReceived bytes read from the transport
 * @param messagesReceived frames decoded into messages
 * @param bytesSkipped bytes that were not part of a decoded message: garbage, truncated or
 *     corrupt frames, and frames of messages the dialect does not know (exact whenever the
 *     reader has caught up with the input)
 * @param crcErrors frames of a known message whose checksum failed (truncated frames too)
 * @param unknownMessages frames whose message id the ArduPilot dialect does not know
 * @param decodeErrors frames with a good checksum whose payload could not be decoded
 * @param handlerErrors messages whose handling threw (logged; the reader went on)
 * @param messagesSent messages written to the transport
 * @param sendErrors messages that could not be written (link down, or a write failed)
 * @param connects times the transport was opened
 * @param disconnects times an open transport was lost or closed for a reconnect
 */
public record LinkStats(long bytesReceived, long messagesReceived, long bytesSkipped,
        long crcErrors, long unknownMessages, long decodeErrors, long handlerErrors,
        long messagesSent, long sendErrors, long connects, long disconnects) {
}
