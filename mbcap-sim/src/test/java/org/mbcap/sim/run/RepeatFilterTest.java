package org.mbcap.sim.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.DecodeResult;
import org.mbcap.beacon.PointEncoding;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.beacon.RejectReason;
import org.mbcap.geo.UtmPoint;

/** Only copies that would change nothing at the receiver are spared. */
class RepeatFilterTest {

    private static final BeaconCodec CODEC = new BeaconCodec(PointEncoding.DOUBLE);
    private static final long MS = 1_000_000L;

    private static byte[] beacon(ProtocolState state, long ageNanos) {
        return beacon(7, state, ageNanos);
    }

    private static byte[] beacon(long from, ProtocolState state, long ageNanos) {
        return CODEC.encode(new Beacon(from, 0, state, false, Beacon.NO_UAV, 10f, 0f, ageNanos,
                List.of(new UtmPoint(1, 2, 3))));
    }

    @Test
    void aResendIsSkippedOnlyForReceiversThatHoldThePreviousCopy() {
        RepeatFilter f = new RepeatFilter(CODEC);
        byte[] first = beacon(ProtocolState.NORMAL, 0);
        // Receivers 0 and 1 get the first copy; receiver 2 lost it.
        assertThat(f.accept(7, first, first.length, 0, 1000 * MS)).isNotNull();
        assertThat(f.accept(7, first, first.length, 1, 1000 * MS)).isNotNull();
        byte[] resend = beacon(ProtocolState.NORMAL, 200 * MS);
        assertThat(f.accept(7, resend, resend.length, 0, 1200 * MS)).isNull();
        // The resend is decoded only for the receiver that needs it, and decodes in full.
        assertThat(f.accept(7, resend, resend.length, 2, 1200 * MS))
                .isEqualTo(CODEC.decode(resend));
        assertThat(f.skipped()).isEqualTo(1);
    }

    @Test
    void aResendWithABrokenAgeReachesEveryReceiverAsRejected() {
        RepeatFilter f = heardFirst(ProtocolState.NORMAL);
        byte[] broken = beacon(ProtocolState.NORMAL, 0);
        BeaconCodec.patch(broken, 0, ProtocolState.NORMAL, false, Beacon.NO_UAV, -5);
        DecodeResult got = f.accept(7, broken, broken.length, 0, 1200 * MS);
        assertThat(got).isInstanceOf(DecodeResult.Rejected.class);
        assertThat(((DecodeResult.Rejected) got).reason()).isEqualTo(RejectReason.NEGATIVE_AGE);
        assertThat(f.skipped()).isZero();
    }

    @Test
    void aWholeFrameAtOnceDecidesAsEachReceiverInTurn() {
        // Random receivers hear random copies of three senders' beacons, resends and new
        // predictions mixed: acceptAll must pick exactly the receivers accept picks.
        SplittableRandom random = new SplittableRandom(5);
        RepeatFilter one = new RepeatFilter(CODEC);
        RepeatFilter all = new RepeatFilter(CODEC);
        int[] receivers = new int[150];
        int[] takers = new int[150];
        long now = 1000 * MS;
        int took = 0;
        for (int frame = 0; frame < 400; frame++) {
            now += 40 * MS;
            long from = 1 + random.nextInt(3);
            ProtocolState state = random.nextInt(10) == 0 ? ProtocolState.STAND_STILL
                    : ProtocolState.NORMAL;
            long age = random.nextInt(5) == 0 ? 0 : (now / MS % 1000) * MS;
            byte[] data = beacon(from, state, age);
            int count = 0;
            for (int r = 0; r < receivers.length; r++) {
                if (random.nextInt(3) > 0) {
                    receivers[count++] = r;
                }
            }
            List<Integer> expected = new ArrayList<>();
            DecodeResult copy = null;
            for (int k = 0; k < count; k++) {
                DecodeResult c = one.accept(from, data, data.length, receivers[k], now);
                if (c != null) {
                    expected.add(receivers[k]);
                    copy = c;
                }
            }
            int taking = all.acceptAll(from, data, data.length, receivers, count, now, takers);
            assertThat(Arrays.stream(takers, 0, taking).boxed().toList())
                    .isEqualTo(expected);
            if (taking > 0) {
                assertThat(all.lastCopy()).isEqualTo(copy);
            }
            took += taking;
        }
        assertThat(all.skipped()).isEqualTo(one.skipped()).isPositive();
        assertThat(took).isPositive();
    }

    @Test
    void aChangedStateIsDelivered() {
        RepeatFilter f = heardFirst(ProtocolState.NORMAL);
        byte[] patched = beacon(ProtocolState.STAND_STILL, 200 * MS);
        assertThat(f.accept(7, patched, patched.length, 0, 1200 * MS)).isNotNull();
    }

    @Test
    void aNewPredictionWithTheSameContentIsDelivered() {
        // A hovering UAV rebuilds the same points a second later: its data is younger.
        RepeatFilter f = heardFirst(ProtocolState.GO_ON_PLEASE);
        byte[] rebuilt = beacon(ProtocolState.GO_ON_PLEASE, 0);
        assertThat(f.accept(7, rebuilt, rebuilt.length, 0, 2000 * MS)).isNotNull();
        assertThat(f.skipped()).isZero();
    }

    /** A filter whose receiver 0 got UAV 7's first beacon, in {@code state}, at 1000 ms. */
    private static RepeatFilter heardFirst(ProtocolState state) {
        RepeatFilter f = new RepeatFilter(CODEC);
        byte[] first = beacon(state, 0);
        assertThat(f.accept(7, first, first.length, 0, 1000 * MS)).isNotNull();
        return f;
    }
}
