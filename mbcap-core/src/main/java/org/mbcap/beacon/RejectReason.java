package org.mbcap.beacon;

/** Why {@link BeaconCodec#decode} refused a datagram; each reason is counted apart. */
public enum RejectReason {
    /** Fewer bytes than the 40-byte header. */
    TOO_SHORT,
    /** The point count field is negative or above {@link Beacon#MAX_POINTS}. */
    BAD_POINT_COUNT,
    /** The datagram length is not 40 + n times the point size. */
    LENGTH_MISMATCH,
    /** The state field names no state of Fig. 2. */
    UNKNOWN_STATE,
    /** The landing flag is neither 0 nor 1. */
    BAD_LANDING_FLAG,
    /** A speed or a coordinate is NaN or infinite. */
    NOT_FINITE,
    /** A speed is negative. */
    NEGATIVE_SPEED,
    /** The age of the data is negative. */
    NEGATIVE_AGE,
    /** Authentication is required and the beacon carries no trailer (issue 7). */
    UNSIGNED,
    /** Authentication is required and the trailer names a key this UAV does not hold. */
    UNKNOWN_KEY,
    /** The trailer's tag is not the HMAC of the beacon under the key it names. */
    BAD_SIGNATURE,
    /** The trailer's counter is not above the last one accepted from that sender. */
    REPLAYED,
    /**
     * The trailer's epoch is below the last one accepted from that sender: a beacon of an
     * earlier start replayed, or a sender that restarted with its clock behind and without its
     * saved epoch (docs/security.md).
     */
    OLD_EPOCH,
    /** Authentication is required and the trailer is of a version this UAV does not speak. */
    UNKNOWN_TRAILER,
    /** The beacon table holds as many senders as it may and this one is new (insecure mode). */
    TABLE_FULL
}
