package org.mbcap.sim.run;

import java.util.Arrays;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.DecodeResult;
import org.mbcap.sim.engine.RandomStreams;

/**
 * Decodes each simulated transmission once, and spares a receiver a datagram that would
 * change nothing: a resend of the beacon it already holds from that sender.
 *
 * <p>Between two predictions a UAV resends the same beacon four times with only the age
 * changed (reference §2.2). A receiver that got the previous copy would store an equal beacon
 * whose data time differs by the channel's deferral (microseconds), so the fast-time engine
 * skips it; one that missed the previous copy gets it as usual. Fleets of hundreds of UAVs
 * spend most of their time in these deliveries, each touching another UAV's memory. Copies
 * whose state, landing flag, avoided id or points changed are always delivered, and so is a
 * new prediction with the same content (a hovering UAV's): its data is a second younger.
 *
 * <p>A transmission's own work (decode, compare with the sender's previous one) is done once;
 * what each receiver costs is one bit read and one bit set in the sender's two bit sets,
 * plain {@code long[]}s indexed by receiver, and senders are found in an open-addressing
 * table keyed by the primitive id (no boxing).
 */
final class RepeatFilter {

    /** What is known of one sender: its last transmission, and who got it and the one before. */
    private static final class Sender {
        final long id;
        byte[] last;
        int lastLength;
        long lastDataTime;
        long[] previous = new long[1];
        long[] current = new long[1];

        Sender(long id) {
            this.id = id;
        }
    }

    /** The bit set of a transmission that is no resend: no receiver holds it yet. */
    private static final long[] NONE = new long[0];
    /** Data times of two copies of one prediction differ by channel deferral only [ns]. */
    private static final long SAME_DATA = 20_000_000L;

    private final BeaconCodec codec;
    /** Power-of-two sized, at most half full; null slots are free. */
    private Sender[] senders = new Sender[64];
    private int senderCount;
    private byte[] transmission;
    private DecodeResult decoded;
    private Sender sender;
    private boolean repeat;
    private long skipped;
    /** One receiver, for {@link #accept}: in, and out as the taker. */
    private final int[] one = new int[1];

    RepeatFilter(BeaconCodec codec) {
        this.codec = codec;
    }

    /**
     * Returns the decoded copy for receiver {@code receiverIndex}, or null if it already holds
     * an equal beacon from {@code fromId}. Every receiver of one transmission gets the same
     * {@code data} array (the channel's contract), which is how transmissions are told apart.
     */
    DecodeResult accept(long fromId, byte[] data, int length, int receiverIndex, long now) {
        one[0] = receiverIndex;
        return acceptAll(fromId, data, length, one, 1, now, one) > 0 ? decoded : null;
    }

    /**
     * As {@link #accept} for each of the first {@code count} {@code receivers} of one
     * transmission, in order: writes those that get a copy into {@code takers} (which must
     * hold {@code count}) and returns how many; their copy is {@link #lastCopy()}.
     */
    int acceptAll(long fromId, byte[] data, int length, int[] receivers, int count, long now,
            int[] takers) {
        begin(fromId, data, length, now);
        // The bit sets in locals: this loop runs for every receiver of every frame.
        long[] previous = repeat ? sender.previous : NONE;
        long[] current = sender.current;
        int taking = 0;
        for (int k = 0; k < count; k++) {
            int r = receivers[k];
            int word = r >>> 6;
            long bit = 1L << r;
            if (word >= current.length) {
                current = Arrays.copyOf(current, Math.max(word + 1, 2 * current.length));
                sender.current = current;
            }
            current[word] |= bit;
            if (word < previous.length && (previous[word] & bit) != 0) {
                skipped++;
            } else {
                takers[taking++] = r;
            }
        }
        if (taking > 0 && decoded == null) {
            decoded = codec.decode(data, 0, length);
        }
        return taking;
    }

    /** Returns the decoded copy of the last transmission handed to a receiver. */
    DecodeResult lastCopy() {
        return decoded;
    }

    /** Starts on a transmission not seen before: who sent it, and is it a resend. */
    private void begin(long fromId, byte[] data, int length, long now) {
        if (data == transmission) {
            return;
        }
        transmission = data;
        sender = sender(fromId);
        // A resend of a beacon that decoded is dated from its age field alone: it decodes
        // too (its other bytes did), and only its receivers that missed the previous copy
        // need it decoded. Most frames are such resends; decoding each was most of a run's
        // garbage.
        boolean resend = sender.last != null && sender.lastDataTime != Long.MIN_VALUE
                && BeaconCodec.sameButAge(sender.last, sender.lastLength, data, length);
        long dataTime;
        if (resend) {
            decoded = null;
            long age = BeaconCodec.peekAgeNanos(data, 0, length);
            dataTime = age >= 0 ? now - age : Long.MIN_VALUE;
        } else {
            decoded = codec.decode(data, 0, length);
            dataTime = decoded instanceof DecodeResult.Decoded d
                    ? now - d.beacon().ageNanos() : Long.MIN_VALUE;
        }
        repeat = resend && dataTime != Long.MIN_VALUE
                && Math.abs(dataTime - sender.lastDataTime) <= SAME_DATA;
        sender.lastDataTime = dataTime;
        long[] swap = sender.previous;
        sender.previous = sender.current;
        sender.current = swap;
        Arrays.fill(swap, 0L);
        sender.last = data;
        sender.lastLength = length;
    }

    /** Returns the copies skipped so far. */
    long skipped() {
        return skipped;
    }

    /** Returns the sender with id {@code id}, added if new. */
    private Sender sender(long id) {
        int mask = senders.length - 1;
        int i = (int) RandomStreams.mix(id) & mask;
        while (senders[i] != null) {
            if (senders[i].id == id) {
                return senders[i];
            }
            i = (i + 1) & mask;
        }
        Sender added = new Sender(id);
        senders[i] = added;
        if (++senderCount * 2 > senders.length) {
            Sender[] old = senders;
            senders = new Sender[2 * old.length];
            for (Sender x : old) {
                if (x != null) {
                    int j = (int) RandomStreams.mix(x.id) & (senders.length - 1);
                    while (senders[j] != null) {
                        j = (j + 1) & (senders.length - 1);
                    }
                    senders[j] = x;
                }
            }
        }
        return added;
    }
}
