package org.mbcap.beacon;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.crypto.Mac;
import javax.crypto.ShortBufferException;

/**
 * Checks the authentication trailer of each beacon a UAV hears (docs/security.md): the tag
 * must be the HMAC under the key the trailer names, and the trailer's (epoch, counter) above
 * the last one accepted from that sender. With {@code required}, unsigned beacons, unknown
 * keys and unknown trailer versions are refused too; without it (the explicit {@code
 * --insecure}), they pass as they always did, so signed and unsigned UAVs fly together. A
 * wrong tag or a replay under a held key is refused either way: that is a forgery, not an old
 * UAV.
 *
 * <p>What it remembers is bounded whatever arrives: a sender enters only with a beacon whose
 * tag is right (a stranger without the key cannot add one), and beyond {@link #MAX_SENDERS}
 * the sender accepted least recently is forgotten. The cheap checks run first: the size, the
 * trailer's magic and key id, then the sequence against the sender's last one (a replay costs
 * no HMAC), and the HMAC last. The last accepted sequences can be {@linkplain #snapshot()
 * saved} and {@linkplain #restore(Map) restored}, so a receiver that restarts still refuses
 * the beacons it heard before.
 *
 * <p>One per receiver, called by one thread (the Listener); {@link #snapshot()} and {@link
 * #restore(Map)} may come from another. Malformed datagrams pass through untouched, for the
 * codec to refuse with its own reason.
 */
public final class BeaconVerifier {

    /** The most senders whose last sequence is remembered. */
    public static final int MAX_SENDERS = 4096;

    private final BeaconCodec codec;
    private final boolean required;
    private final Map<Integer, Mac> macs = new HashMap<>();
    /** Sender id to the last accepted sequence, least recently accepted first. */
    private final LinkedHashMap<Long, long[]> last = new LinkedHashMap<>(64, 0.75f, true) {
        @Override
        protected boolean removeEldestEntry(Map.Entry<Long, long[]> eldest) {
            return size() > MAX_SENDERS;
        }
    };
    private final byte[] tag = new byte[32];
    private int beaconLength;
    // What the last refusal was about, for a log line (built only when one is written).
    private long refusedSender;
    private long refusedSequence = -1;
    private long refusedLast = -1;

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
    public synchronized RejectReason check(byte[] data, int offset, int length) {
        beaconLength = length;
        refusedSequence = -1;
        refusedLast = -1;
        if (length < BeaconCodec.HEADER_BYTES) {
            return null;
        }
        ByteBuffer b = ByteBuffer.wrap(data, offset, length).slice()
                .order(ByteOrder.LITTLE_ENDIAN);
        refusedSender = b.getLong(0);
        int n = b.getShort(BeaconCodec.OFF_COUNT);
        if (n < 0 || n > Beacon.MAX_POINTS) {
            return null;
        }
        int base = codec.size(n);
        if (!BeaconTrailer.present(data, offset, length, base)) {
            return required ? RejectReason.UNSIGNED : null;
        }
        Mac mac = macs.get(b.getInt(base + BeaconTrailer.OFF_KEY_ID));
        if (mac == null || !BeaconTrailer.current(data, offset + base)) {
            if (required) {
                return mac == null ? RejectReason.UNKNOWN_KEY : RejectReason.UNKNOWN_TRAILER;
            }
            beaconLength = base;
            return null;
        }
        long sender = b.getLong(0);
        long sequence = BeaconTrailer.sequence(b.getInt(base + BeaconTrailer.OFF_EPOCH),
                b.getInt(base + BeaconTrailer.OFF_COUNTER));
        long[] seen = last.get(sender);
        if (seen != null && Long.compareUnsigned(sequence, seen[0]) <= 0) {
            refusedSequence = sequence;
            refusedLast = seen[0];
            return BeaconTrailer.epochOf(sequence) < BeaconTrailer.epochOf(seen[0])
                    ? RejectReason.OLD_EPOCH : RejectReason.REPLAYED;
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
        if (seen == null) {
            last.put(sender, new long[] {sequence});
        } else {
            seen[0] = sequence;
        }
        beaconLength = base;
        return null;
    }

    /** Returns how many bytes of the last accepted datagram are the beacon. */
    public synchronized int beaconLength() {
        return beaconLength;
    }

    /**
     * Describes the last refusal for a log line: the sender it claimed and, for a replay or an
     * old epoch, the sequences compared.
     */
    public synchronized String describeLastRefusal() {
        if (refusedSequence < 0) {
            return "sender " + refusedSender;
        }
        return "sender " + refusedSender + ": epoch " + BeaconTrailer.epochOf(refusedSequence)
                + " counter " + BeaconTrailer.counterOf(refusedSequence) + ", not above epoch "
                + BeaconTrailer.epochOf(refusedLast) + " counter "
                + BeaconTrailer.counterOf(refusedLast) + " accepted before";
    }

    /** Returns the last accepted sequence of every sender remembered. */
    public synchronized Map<Long, Long> snapshot() {
        Map<Long, Long> out = new HashMap<>();
        last.forEach((id, s) -> out.put(id, s[0]));
        return out;
    }

    /**
     * Remembers {@code sequences} (sender id to last accepted sequence, as {@link #snapshot()}
     * gave them), keeping whichever is higher where this verifier knows the sender already.
     */
    public synchronized void restore(Map<Long, Long> sequences) {
        sequences.forEach((id, s) -> {
            long[] seen = last.get(id);
            if (seen == null) {
                last.put(id, new long[] {s});
            } else if (Long.compareUnsigned(s, seen[0]) > 0) {
                seen[0] = s;
            }
        });
    }

    /** Returns how many senders are remembered. */
    public synchronized int senders() {
        return last.size();
    }
}
