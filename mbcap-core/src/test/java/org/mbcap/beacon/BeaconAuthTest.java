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
        assertThat(signer.nextCounter()).isEqualTo(101);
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

        byte[] flipped = second.clone();
        flipped[45] ^= 1;  // one bit of a coordinate
        assertThat(v.check(flipped, 0, flipped.length)).isEqualTo(RejectReason.BAD_SIGNATURE);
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
