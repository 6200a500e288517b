package org.mbcap.beacon;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import javax.crypto.Mac;
import javax.crypto.ShortBufferException;

/**
 * Appends the authentication trailer ({@link BeaconTrailer}) to each beacon a UAV sends:
 * a fresh counter and the truncated HMAC. One per sender; not thread-safe (the Beaconing task
 * owns it).
 */
public final class BeaconSigner {

    private final BeaconKey key;
    private final BeaconCodec codec;
    private final Mac mac;
    private final byte[] tag = new byte[32];
    private long counter;

    /**
     * Signs with {@code key} beacons encoded by {@code codec}, counting from {@code
     * firstCounter}; a node that restarts must start above its last counter (a deployment
     * starts from the wall clock in microseconds), or the others take its beacons for replays.
     */
    public BeaconSigner(BeaconKey key, BeaconCodec codec, long firstCounter) {
        this.key = key;
        this.codec = codec;
        this.mac = key.newMac();
        this.counter = firstCounter;
    }

    /** Returns the key id the trailer names. */
    public int keyId() {
        return key.id();
    }

    /** Returns the counter the next beacon will carry. */
    public long nextCounter() {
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
        b.putInt(base + 4, key.id());
        b.putLong(base + 8, counter++);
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
}
