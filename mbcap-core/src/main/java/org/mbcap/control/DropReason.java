package org.mbcap.control;

/**
 * Why a control message was dropped, in the order the checks run (docs/protocol.md,
 * "Checks"). Each reason is counted apart.
 */
public enum DropReason {
    /** Shorter than the header. */
    TOO_SHORT,
    /** Longer than {@link ControlProtocol#MAX_DATAGRAM_BYTES}. */
    OVERSIZED,
    /** Not a control message (wrong magic bytes). */
    BAD_MAGIC,
    /** A version this code does not speak. */
    UNKNOWN_VERSION,
    /** A message type this version does not define. */
    UNKNOWN_TYPE,
    /** The header's flags or body length do not match the datagram. */
    BAD_HEADER,
    /** Not signed, and this side holds a fleet key. */
    UNSIGNED,
    /** Signed with another fleet's key (the key id differs). */
    WRONG_KEY,
    /** The HMAC does not match: altered, or forged. */
    BAD_SIGNATURE,
    /** The body breaks the format (a bad code, a NaN, a bad string). */
    MALFORMED,
    /** Sent outside the time window around this side's clock: stale, or from the future. */
    STALE,
    /** Its counter is not above the last one accepted from its sender: a replay. */
    REPLAYED
}
