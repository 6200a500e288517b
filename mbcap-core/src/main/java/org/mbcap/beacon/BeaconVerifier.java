package org.mbcap.beacon;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import javax.crypto.Mac;
import javax.crypto.ShortBufferException;

/**
 * Checks the authentication trailer of each beacon a UAV hears (issue 7): the tag must be the
 * HMAC under the key the trailer names, and the counter above the last one accepted from that
 * sender. With {@code required}, unsigned beacons and unknown keys are refused too; without
 * it, unsigned beacons (and those of keys this UAV does not hold) pass as they always did, so
 * signed and unsigned UAVs fly together. A wrong tag or a replay under a held key is refused
 * either way: that is a forgery, not an old UAV.
 *
 * <p>One per receiver; not thread-safe (the Listener owns it). Malformed datagrams pass
 * through untouched, for the codec to refuse with its own reason.
 */
public final class BeaconVerifier {

    private final BeaconCodec codec;
    private final boolean required;
    private final Map<Integer, Mac> macs = new HashMap<>();
    private final Map<Long, long[]> lastCounter = new HashMap<>();
    private final byte[] tag = new byte[32];
    private int beaconLength;

    /** Verifies with {@code keys} beacons of {@code codec}; {@code required} refuses unsigned. */
    public BeaconVerifier(BeaconCodec codec, List<BeaconKey> keys, boolean required) {
        this.codec = codec;
        this.required = required;
        for (BeaconKey k : keys) {
            macs.put(k.id(), k.newMac());
        }
    }

    /** Tells whether unsigned beacons are refused. */
    public boolean required() {
        return required;
    }

    /**
     * Checks the datagram of {@code length} bytes at {@code offset}. Returns null if it may be
     * decoded, as {@link #beaconLength()} bytes (the trailer left out), or why it is refused.
     */
    public RejectReason check(byte[] data, int offset, int length) {
        beaconLength = length;
        if (length < BeaconCodec.HEADER_BYTES) {
            return null;
        }
        ByteBuffer b = ByteBuffer.wrap(data, offset, length).slice()
                .order(ByteOrder.LITTLE_ENDIAN);
        int n = b.getShort(BeaconCodec.OFF_COUNT);
        if (n < 0 || n > Beacon.MAX_POINTS) {
            return null;
        }
        int base = codec.size(n);
        if (!BeaconTrailer.present(data, offset, length, base)) {
            return required ? RejectReason.UNSIGNED : null;
        }
        Mac mac = macs.get(b.getInt(base + 4));
        if (mac == null) {
            if (required) {
                return RejectReason.UNKNOWN_KEY;
            }
            beaconLength = base;
            return null;
        }
        mac.update(data, offset, base + BeaconTrailer.SIGNED_BYTES);
        try {
            mac.doFinal(tag, 0);
        } catch (ShortBufferException e) {
            throw new IllegalStateException("HMAC-SHA256 gives 32 bytes", e);
        }
        int diff = 0;  // constant time: no early exit that times the first wrong byte
        for (int i = 0; i < BeaconTrailer.TAG_BYTES; i++) {
            diff |= tag[i] ^ data[offset + base + BeaconTrailer.SIGNED_BYTES + i];
        }
        if (diff != 0) {
            return RejectReason.BAD_SIGNATURE;
        }
        long sender = b.getLong(0);
        long counter = b.getLong(base + 8);
        long[] last = lastCounter.get(sender);
        if (last != null && Long.compareUnsigned(counter, last[0]) <= 0) {
            return RejectReason.REPLAYED;
        }
        if (last == null) {
            lastCounter.put(sender, new long[] {counter});
        } else {
            last[0] = counter;
        }
        beaconLength = base;
        return null;
    }

    /** Returns how many bytes of the last accepted datagram are the beacon. */
    public int beaconLength() {
        return beaconLength;
    }
}
