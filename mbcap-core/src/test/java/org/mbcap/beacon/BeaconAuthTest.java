package org.mbcap.beacon;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mbcap.geo.UtmPoint;

/**
 * The authentication trailer (issue 7): signed beacons verify and decode to the beacon that
 * was signed; a wrong key, a flipped bit, a replay and (when required) a missing signature are
 * refused with their own reasons; unsigned and signed beacons interoperate when not required.
 */
class BeaconAuthTest {

    private static final BeaconCodec CODEC = new BeaconCodec(PointEncoding.DOUBLE);
    private static final byte[] FLEET = "0123456789abcdef0123456789abcdef".getBytes();
    private static final BeaconKey KEY = BeaconKey.derive(7, FLEET);

    private static Beacon beacon(long id, int points) {
        List<UtmPoint> p = new ArrayList<>();
        for (int i = 0; i < points; i++) {
            p.add(new UtmPoint(725_000 + i, 4_372_000, 30));
        }
        return new Beacon(id, 1, ProtocolState.NORMAL, false, Beacon.NO_UAV, 10f, 9.5f, 0, p);
    }

    private static byte[] signed(BeaconSigner signer, Beacon b) {
        byte[] buf = new byte[BeaconCodec.MAX_DATAGRAM_BYTES];
        CODEC.encode(b, buf);
        return Arrays.copyOf(buf, signer.sign(buf));
    }

    @Test
    void aSignedBeaconVerifiesAndDecodesToWhatWasSigned() {
        BeaconSigner signer = new BeaconSigner(KEY, CODEC, 100);
        byte[] d = signed(signer, beacon(3, 5));
        assertThat(d).hasSize(CODEC.size(5) + BeaconTrailer.BYTES);
        BeaconVerifier v = new BeaconVerifier(CODEC, List.of(KEY), true);
        assertThat(v.check(d, 0, d.length)).isNull();
        assertThat(v.beaconLength()).isEqualTo(CODEC.size(5));
        assertThat(CODEC.decode(d)).isEqualTo(new DecodeResult.Decoded(beacon(3, 5)));
        assertThat(signer.epoch()).isEqualTo(100);
        assertThat(signer.nextCounter()).isEqualTo(2);
        byte[] t = Arrays.copyOfRange(d, CODEC.size(5), d.length);
        assertThat(new String(t, 0, 4, java.nio.charset.StandardCharsets.US_ASCII))
                .isEqualTo("MBA2");
        java.nio.ByteBuffer b = java.nio.ByteBuffer.wrap(t).order(java.nio.ByteOrder.LITTLE_ENDIAN);
        assertThat(b.getInt(4)).as("key id").isEqualTo(7);
        assertThat(b.getInt(8)).as("epoch").isEqualTo(100);
        assertThat(b.getInt(12)).as("counter").isEqualTo(1);
    }

    /** Attack 5 of issue 23: a restart with the clock behind took a sender's counters back. */
    @Test
    void aSenderRestartedInAHigherEpochIsHeardAtOnceAndItsEarlierEpochIsRefused() {
        BeaconVerifier v = new BeaconVerifier(CODEC, List.of(KEY), true);
        BeaconSigner before = new BeaconSigner(KEY, CODEC, 1_700_000_000);
        List<byte[]> recorded = new ArrayList<>();
        for (int i = 0; i < 50; i++) {
            recorded.add(signed(before, beacon(3, 5)));
            byte[] d = recorded.get(i);
            assertThat(v.check(d, 0, d.length)).isNull();
        }
        // Restarted: the epoch is the saved one plus one, whatever the clock says.
        BeaconSigner after = new BeaconSigner(KEY, CODEC, 1_700_000_001);
        for (int i = 0; i < 20; i++) {
            byte[] d = signed(after, beacon(3, 5));
            assertThat(v.check(d, 0, d.length)).as("beacon %d after the restart", i).isNull();
        }
        for (byte[] old : recorded) {
            assertThat(v.check(old, 0, old.length)).isEqualTo(RejectReason.OLD_EPOCH);
        }
        assertThat(v.describeLastRefusal()).contains("sender 3").contains("epoch 1700000000")
                .contains("not above epoch 1700000001 counter 20");
    }

    /** Attack 4 of issue 23: a receiver that restarted accepted beacons recorded earlier. */
    @Test
    void aReceiverRestoredFromItsSavedStateRefusesWhatItHeardBeforeItsRestart() {
        BeaconVerifier first = new BeaconVerifier(CODEC, List.of(KEY), true);
        BeaconSigner sender = new BeaconSigner(KEY, CODEC, 42);
        List<byte[]> recorded = new ArrayList<>();
        for (int i = 0; i < 73; i++) {
            byte[] d = signed(sender, beacon(9, 3));
            recorded.add(d);
            assertThat(first.check(d, 0, d.length)).isNull();
        }
        java.util.Map<Long, Long> saved = first.snapshot();
        assertThat(saved).isEqualTo(java.util.Map.of(9L, BeaconTrailer.sequence(42, 73)));

        BeaconVerifier restarted = new BeaconVerifier(CODEC, List.of(KEY), true);
        restarted.restore(saved);
        for (byte[] d : recorded) {
            assertThat(restarted.check(d, 0, d.length)).isEqualTo(RejectReason.REPLAYED);
        }
        byte[] next = signed(sender, beacon(9, 3));
        assertThat(restarted.check(next, 0, next.length)).isNull();
        // Restoring an older state never takes a sender back.
        restarted.restore(java.util.Map.of(9L, BeaconTrailer.sequence(41, 5)));
        assertThat(restarted.snapshot()).containsEntry(9L, BeaconTrailer.sequence(42, 74));
    }

    /** Attack 1 of issue 23: per-sender state keyed by what a datagram claims. */
    @Test
    void forgeriesUnderFreshIdsNeverEnterTheVerifiersMemory() {
        BeaconVerifier v = new BeaconVerifier(CODEC, List.of(KEY), true);
        BeaconSigner stranger = new BeaconSigner(BeaconKey.derive(7,
                "a stranger's guess at the secret".getBytes()), CODEC, 1);
        byte[] buf = new byte[BeaconCodec.MAX_DATAGRAM_BYTES];
        for (long id = 1; id <= 20_000; id++) {
            CODEC.encode(beacon(id, 1), buf);
            int n = stranger.sign(buf);
            assertThat(v.check(buf, 0, n)).isEqualTo(RejectReason.BAD_SIGNATURE);
        }
        assertThat(v.senders()).isZero();
        // Key holders are bounded too: the one accepted least recently goes first.
        BeaconSigner member = new BeaconSigner(KEY, CODEC, 1);
        for (long id = 1; id <= BeaconVerifier.MAX_SENDERS + 10; id++) {
            CODEC.encode(beacon(id, 1), buf);
            int n = member.sign(buf);
            assertThat(v.check(buf, 0, n)).isNull();
        }
        assertThat(v.senders()).isEqualTo(BeaconVerifier.MAX_SENDERS);
        assertThat(v.snapshot()).doesNotContainKey(1L).containsKey(11L)
                .containsKey((long) BeaconVerifier.MAX_SENDERS + 10);
    }

    @Test
    void aTrailerOfAnotherVersionIsRefusedWhenRequiredAndSkippedWhenNot() {
        byte[] d = signed(new BeaconSigner(KEY, CODEC, 1), beacon(3, 2));
        d[CODEC.size(2) + 3] = '1';  // "MBA1", the first version
        assertThat(new BeaconVerifier(CODEC, List.of(KEY), true).check(d, 0, d.length))
                .isEqualTo(RejectReason.UNKNOWN_TRAILER);
        BeaconVerifier lax = new BeaconVerifier(CODEC, List.of(KEY), false);
        assertThat(lax.check(d, 0, d.length)).isNull();
        assertThat(lax.beaconLength()).isEqualTo(CODEC.size(2));
        assertThat(CODEC.decode(d)).isEqualTo(new DecodeResult.Decoded(beacon(3, 2)));
    }

    @Test
    void everyForgeryIsRefusedWithItsReason() {
        BeaconSigner signer = new BeaconSigner(KEY, CODEC, 1);
        byte[] first = signed(signer, beacon(3, 5));
        byte[] second = signed(signer, beacon(3, 5));
        BeaconVerifier v = new BeaconVerifier(CODEC, List.of(KEY), true);
        assertThat(v.check(second, 0, second.length)).isNull();
        assertThat(v.check(first, 0, first.length)).as("an older counter")
                .isEqualTo(RejectReason.REPLAYED);
        assertThat(v.check(second, 0, second.length)).as("the same datagram again")
                .isEqualTo(RejectReason.REPLAYED);

        // A copy of an accepted beacon is a replay before its tag is even computed (no HMAC
        // spent on it); a fresh one altered in flight fails the tag.
        byte[] third = signed(signer, beacon(3, 5));
        byte[] flipped = third.clone();
        flipped[45] ^= 1;  // one bit of a coordinate
        assertThat(v.check(flipped, 0, flipped.length)).isEqualTo(RejectReason.BAD_SIGNATURE);
        byte[] counterUp = third.clone();
        counterUp[CODEC.size(5) + 12] ^= 0x10;  // the trailer's counter, to pass as fresh
        assertThat(v.check(counterUp, 0, counterUp.length))
                .isEqualTo(RejectReason.BAD_SIGNATURE);
        assertThat(v.check(third, 0, third.length)).as("the original still passes").isNull();
        byte[] renamed = second.clone();
        renamed[0] = 99;  // claims another sender
        assertThat(v.check(renamed, 0, renamed.length)).isEqualTo(RejectReason.BAD_SIGNATURE);

        byte[] otherFleet = signed(new BeaconSigner(BeaconKey.derive(7,
                "another fleet's secret, 32 bytes".getBytes()), CODEC, 5), beacon(4, 2));
        assertThat(v.check(otherFleet, 0, otherFleet.length)).as("same key id, other secret")
                .isEqualTo(RejectReason.BAD_SIGNATURE);
        byte[] unknownKey = signed(new BeaconSigner(BeaconKey.derive(8, FLEET), CODEC, 5),
                beacon(4, 2));
        assertThat(v.check(unknownKey, 0, unknownKey.length))
                .isEqualTo(RejectReason.UNKNOWN_KEY);
        byte[] plain = CODEC.encode(beacon(4, 2));
        assertThat(v.check(plain, 0, plain.length)).isEqualTo(RejectReason.UNSIGNED);
    }

    @Test
    void withoutRequiringSignedAndUnsignedBeaconsBothPass() {
        BeaconVerifier lax = new BeaconVerifier(CODEC, List.of(KEY), false);
        byte[] plain = CODEC.encode(beacon(4, 2));
        assertThat(lax.check(plain, 0, plain.length)).isNull();
        byte[] unknownKey = signed(new BeaconSigner(BeaconKey.derive(8, FLEET), CODEC, 5),
                beacon(4, 2));
        assertThat(lax.check(unknownKey, 0, unknownKey.length)).isNull();
        // A UAV without any key decodes signed beacons, skipping the trailer.
        byte[] d = signed(new BeaconSigner(KEY, CODEC, 1), beacon(5, 3));
        assertThat(CODEC.decode(d)).isEqualTo(new DecodeResult.Decoded(beacon(5, 3)));
        // A forgery under a key this UAV holds is refused even when not required.
        d[41] ^= 1;
        assertThat(lax.check(d, 0, d.length)).isEqualTo(RejectReason.BAD_SIGNATURE);
    }

    @Test
    void aFullBeaconDropsItsFarthestPointToMakeRoomForTheTrailer() {
        byte[] d = signed(new BeaconSigner(KEY, CODEC, 1), beacon(3, Beacon.MAX_POINTS));
        assertThat(d.length).isLessThanOrEqualTo(BeaconCodec.MAX_DATAGRAM_BYTES);
        DecodeResult r = CODEC.decode(d);
        assertThat(r).isInstanceOfSatisfying(DecodeResult.Decoded.class, x ->
                assertThat(x.beacon().points()).isEqualTo(beacon(3, Beacon.MAX_POINTS - 1)
                        .points()));
        assertThat(new BeaconVerifier(CODEC, List.of(KEY), true).check(d, 0, d.length))
                .isNull();
        byte[] floats = new byte[BeaconCodec.MAX_DATAGRAM_BYTES];
        BeaconCodec f = new BeaconCodec(PointEncoding.FLOAT);
        f.encode(beacon(3, Beacon.MAX_POINTS), floats);
        assertThat(new BeaconSigner(KEY, f, 1).sign(floats)).as("MBCAP-i keeps all 59")
                .isEqualTo(f.size(Beacon.MAX_POINTS) + BeaconTrailer.BYTES);
    }

    @Test
    void aKeyNeedsEnoughSecretAndNeverPrintsIt() {
        assertThatThrownBy(() -> BeaconKey.derive(1, new byte[8]))
                .isInstanceOf(IllegalArgumentException.class);
        assertThat(KEY.toString()).doesNotContain("0123");
        assertThatThrownBy(() -> new BeaconSecurity(java.util.Optional.empty(), true, 0))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
