package org.mbcap.beacon;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;

/**
 * The optional authentication trailer after a beacon's points (docs/security.md, "The beacon
 * trailer"), version 2, little-endian:
 *
 * <pre>
 * offset size type    field
 *  0     4    bytes   magic "MBA2" (version 2)
 *  4     4    uint32  key id
 *  8     4    uint32  epoch: strictly increasing per sender from one start to the next
 * 12     4    uint32  counter within the epoch, from 1, strictly increasing
 * 16    16    bytes   HMAC-SHA256 over the beacon and trailer bytes 0-15, truncated
 * </pre>
 *
 * A receiver orders a sender's beacons by (epoch, counter): one sequence of 64 bits, epoch
 * high. A start takes an epoch above the last one (the deployment persists it, so a clock that
 * went back does not take the sender back), so the beacons of an earlier start, replayed, are
 * refused, and a restarted sender is heard at once. Version 1 ("MBA1": a 64-bit counter from
 * the wall clock) let a sender whose clock went back be refused as a replay, and is refused
 * as {@link RejectReason#UNKNOWN_TRAILER} by a UAV that checks signatures.
 *
 * <p>A receiver that does not check signatures skips any trailer of this size whose magic
 * starts with "MBA" (the Fig. 3 beacon itself never changes).
 */
public final class BeaconTrailer {

    /** Trailer length [bytes]. */
    public static final int BYTES = 32;
    /** "MBA2" read as a little-endian int. */
    public static final int MAGIC = 0x3241424D;
    /** The three bytes "MBA" every trailer version starts with, as a little-endian int. */
    static final int FAMILY = 0x0041424D;
    /** Bytes of the truncated tag (128 bits; RFC 2104 §5 allows truncation to half). */
    public static final int TAG_BYTES = 16;
    /** Bytes the tag covers beyond the beacon: magic, key id, epoch, counter. */
    static final int SIGNED_BYTES = 16;
    /** Offsets in the trailer. */
    static final int OFF_KEY_ID = 4;
    static final int OFF_EPOCH = 8;
    static final int OFF_COUNTER = 12;

    private BeaconTrailer() {
    }

    /**
     * Tells whether {@code length} bytes at {@code offset} are a beacon of {@code beaconLength}
     * bytes followed by a trailer of any version.
     */
    public static boolean present(byte[] data, int offset, int length, int beaconLength) {
        return length == beaconLength + BYTES
                && (magic(data, offset + beaconLength) & 0x00FF_FFFF) == FAMILY;
    }

    /** Tells whether the trailer at {@code at} is this version. */
    static boolean current(byte[] data, int at) {
        return magic(data, at) == MAGIC;
    }

    /** Returns the sequence of (epoch, counter) as one unsigned 64-bit number, epoch high. */
    public static long sequence(int epoch, int counter) {
        return (Integer.toUnsignedLong(epoch) << 32) | Integer.toUnsignedLong(counter);
    }

    /** Returns the epoch of {@code sequence}. */
    public static long epochOf(long sequence) {
        return sequence >>> 32;
    }

    /** Returns the counter of {@code sequence}. */
    public static long counterOf(long sequence) {
        return sequence & 0xFFFF_FFFFL;
    }

    private static int magic(byte[] data, int at) {
        return ByteBuffer.wrap(data, at, 4).order(ByteOrder.LITTLE_ENDIAN).getInt();
    }
}
