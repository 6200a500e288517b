package org.mbcap.beacon;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import javax.crypto.Mac;
import javax.crypto.ShortBufferException;

/**
 * Appends the authentication trailer ({@link BeaconTrailer}) to each beacon a UAV sends:
 * its epoch, a fresh counter and the truncated HMAC. One per sender; not thread-safe (the
 * Beaconing task owns it).
 */
public final class BeaconSigner {

    private final BeaconKey key;
    private final BeaconCodec codec;
    private final Mac mac;
    private final byte[] tag = new byte[32];
    private int epoch;
    private int counter = 1;

    /**
     * Signs with {@code key} beacons encoded by {@code codec} in {@code epoch} (an unsigned
     * 32-bit number), counting from 1. A node that restarts must take an epoch above the last
     * one it used (a deployment persists it: docs/security.md), or the others take its beacons
     * for replays.
     */
    public BeaconSigner(BeaconKey key, BeaconCodec codec, int epoch) {
        this.key = key;
        this.codec = codec;
        this.mac = key.newMac();
        this.epoch = epoch;
    }

    /** Returns the key id the trailer names. */
    public int keyId() {
        return key.id();
    }

    /** Returns the epoch the next beacon will carry. */
    public int epoch() {
        return epoch;
    }

    /** Returns the counter the next beacon will carry. */
    public int nextCounter() {
        return counter;
    }

    /**
     * Signs the beacon at the start of {@code buffer} (its length follows from its point count)
     * and returns the length of beacon and trailer. If the trailer would not fit a datagram,
     * the farthest predicted points are dropped first (at most one, for 59 double points).
     *
     * @throws IllegalArgumentException if {@code buffer} cannot hold a datagram
     */
    public int sign(byte[] buffer) {
        if (buffer.length < BeaconCodec.MAX_DATAGRAM_BYTES) {
            throw new IllegalArgumentException("a signing buffer holds a whole datagram");
        }
        ByteBuffer b = ByteBuffer.wrap(buffer).order(ByteOrder.LITTLE_ENDIAN);
        int n = b.getShort(BeaconCodec.OFF_COUNT);
        while (n > 0 && codec.size(n) + BeaconTrailer.BYTES > BeaconCodec.MAX_DATAGRAM_BYTES) {
            n--;
        }
        b.putShort(BeaconCodec.OFF_COUNT, (short) n);
        int base = codec.size(n);
        b.putInt(base, BeaconTrailer.MAGIC);
        b.putInt(base + BeaconTrailer.OFF_KEY_ID, key.id());
        b.putInt(base + BeaconTrailer.OFF_EPOCH, epoch);
        b.putInt(base + BeaconTrailer.OFF_COUNTER, counter);
        advance();
        mac.update(buffer, 0, base + BeaconTrailer.SIGNED_BYTES);
        try {
            mac.doFinal(tag, 0);
        } catch (ShortBufferException e) {
            throw new IllegalStateException("HMAC-SHA256 gives 32 bytes", e);
        }
        System.arraycopy(tag, 0, buffer, base + BeaconTrailer.SIGNED_BYTES,
                BeaconTrailer.TAG_BYTES);
        return base + BeaconTrailer.BYTES;
    }

    /** 2^32 - 1 beacons, 27 years at 5 Hz, end an epoch; the next one goes on above it. */
    private void advance() {
        if (counter == -1) {
            epoch++;
            counter = 1;
        } else {
            counter++;
        }
    }
}
