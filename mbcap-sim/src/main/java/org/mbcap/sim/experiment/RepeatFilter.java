package org.mbcap.sim.experiment;

import java.util.Arrays;
import java.util.BitSet;
import java.util.HashMap;
import java.util.Map;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.DecodeResult;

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
 */
final class RepeatFilter {

    /** The verdict for one copy: deliver this decoded beacon, or skip it. */
    private static final class Sender {
        byte[] last;
        int lastLength;
        long lastDataTime;
        BitSet previous = new BitSet();
        BitSet current = new BitSet();
    }

    private static final int AGE_FROM = 30;
    private static final int AGE_TO = 38;
    /** Data times of two copies of one prediction differ by channel deferral only [ns]. */
    private static final long SAME_DATA = 20_000_000L;

    private final BeaconCodec codec;
    private final Map<Long, Sender> senders = new HashMap<>();
    private byte[] transmission;
    private DecodeResult decoded;
    private Sender sender;
    private boolean repeat;
    private long skipped;

    RepeatFilter(BeaconCodec codec) {
        this.codec = codec;
    }

    /**
     * Returns the decoded copy for receiver {@code receiverIndex}, or null if it already holds
     * an equal beacon from {@code fromId}. Every receiver of one transmission gets the same
     * {@code data} array (the channel's contract), which is how transmissions are told apart.
     */
    DecodeResult accept(long fromId, byte[] data, int length, int receiverIndex, long now) {
        if (data != transmission) {
            transmission = data;
            decoded = codec.decode(data, 0, length);
            sender = senders.computeIfAbsent(fromId, k -> new Sender());
            long dataTime = decoded instanceof DecodeResult.Decoded d
                    ? now - d.beacon().ageNanos() : Long.MIN_VALUE;
            repeat = sender.last != null && dataTime != Long.MIN_VALUE
                    && Math.abs(dataTime - sender.lastDataTime) <= SAME_DATA
                    && sameButAge(sender.last, sender.lastLength, data, length);
            sender.lastDataTime = dataTime;
            BitSet swap = sender.previous;
            sender.previous = sender.current;
            sender.current = swap;
            sender.current.clear();
            sender.last = data;
            sender.lastLength = length;
        }
        boolean held = repeat && sender.previous.get(receiverIndex);
        sender.current.set(receiverIndex);
        if (held) {
            skipped++;
            return null;
        }
        return decoded;
    }

    /** Returns the copies skipped so far. */
    long skipped() {
        return skipped;
    }

    private static boolean sameButAge(byte[] a, int la, byte[] b, int lb) {
        return la == lb && Arrays.equals(a, 0, AGE_FROM, b, 0, AGE_FROM)
                && Arrays.equals(a, AGE_TO, la, b, AGE_TO, lb);
    }
}
