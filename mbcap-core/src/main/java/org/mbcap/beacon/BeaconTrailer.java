package org.mbcap.beacon;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;

/**
 * The optional authentication trailer after a beacon's points (issue 7; docs/security.md),
 * little-endian:
 *
 * <pre>
 * offset size type    field
 *  0     4    uint32  magic "MBA1"
 *  4     4    uint32  key id
 *  8     8    uint64  counter, strictly increasing per sender
 * 16    16    bytes   HMAC-SHA256 over the beacon and trailer bytes 0-15, truncated
 * </pre>
 *
 * A receiver that does not check signatures skips it; one that does rejects a wrong tag and a
 * counter it has seen.
 */
public final class BeaconTrailer {

    /** Trailer length [bytes]. */
    public static final int BYTES = 32;
    /** "MBA1" read as a little-endian int. */
    public static final int MAGIC = 0x3141424D;
    /** Bytes of the truncated tag (128 bits; RFC 2104 §5 allows truncation to half). */
    public static final int TAG_BYTES = 16;
    /** Bytes the tag covers beyond the beacon: magic, key id, counter. */
    static final int SIGNED_BYTES = 16;

    private BeaconTrailer() {
    }

    /**
     * Tells whether {@code length} bytes at {@code offset} are a beacon of {@code beaconLength}
     * bytes followed by a trailer.
     */
    public static boolean present(byte[] data, int offset, int length, int beaconLength) {
        return length == beaconLength + BYTES && ByteBuffer.wrap(data, offset + beaconLength,
                4).order(ByteOrder.LITTLE_ENDIAN).getInt() == MAGIC;
    }
}
