package org.mbcap.beacon;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.HexFormat;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.mbcap.geo.UtmPoint;

class BeaconCodecTest {

    private static final BeaconCodec DOUBLES = new BeaconCodec(PointEncoding.DOUBLE);
    private static final BeaconCodec FLOATS = new BeaconCodec(PointEncoding.FLOAT);

    /** Built field by field from Fig. 3 with Python's struct ('<'), not with the codec. */
    private static final byte[] GOLDEN_MBCAP_E = HexFormat.ofDelimiter(" ").parseHex(
            "02 00 00 00 00 00 00 00 "      // id 2
            + "03 00 "                       // event 3
            + "01 00 "                       // state 1: Stand still
            + "00 00 "                       // not landing
            + "01 00 00 00 00 00 00 00 "     // avoiding UAV 1
            + "00 00 20 41 "                 // planned speed 10.0f
            + "00 00 20 40 "                 // speed 2.5f
            + "80 d1 f0 08 00 00 00 00 "     // age 150 000 000 ns
            + "02 00 "                       // 2 points
            + "00 00 00 00 11 20 26 41 "     // x 725000.5
            + "00 00 00 10 88 ad 50 41 "     // y 4372000.25
            + "00 00 00 00 00 00 3e 40 "     // z 30.0
            + "00 00 00 00 24 20 26 41 "     // x 725010.0
            + "00 00 00 10 88 ad 50 41 "     // y 4372000.25
            + "00 00 00 00 00 00 3e 40");    // z 30.0

    private static final Beacon GOLDEN_BEACON = new Beacon(2, 3, ProtocolState.STAND_STILL,
            false, 1, 10.0f, 2.5f, 150_000_000L, List.of(
                    new UtmPoint(725000.5, 4372000.25, 30.0),
                    new UtmPoint(725010.0, 4372000.25, 30.0)));

    /** MBCAP-i: a MAC-sized id, event 65535, Go on please, landing, float32 points. */
    private static final byte[] GOLDEN_MBCAP_I = HexFormat.ofDelimiter(" ").parseHex(
            "56 34 12 eb 27 b8 00 00 ff ff 03 00 01 00 ff ff ff ff ff ff ff ff "
            + "00 00 a0 40 00 00 00 00 00 00 00 00 00 00 00 00 01 00 "
            + "88 00 31 49 40 6c 85 4a 00 00 48 41");

    @Test
    void goldenMbcapEBytesDecodeToTheKnownBeacon() {
        assertThat(GOLDEN_MBCAP_E).hasSize(40 + 2 * 24);
        DecodeResult result = DOUBLES.decode(GOLDEN_MBCAP_E);
        assertThat(result).isEqualTo(new DecodeResult.Decoded(GOLDEN_BEACON));
    }

    @Test
    void theKnownBeaconEncodesToTheGoldenBytes() {
        assertThat(DOUBLES.encode(GOLDEN_BEACON)).isEqualTo(GOLDEN_MBCAP_E);
    }

    @Test
    void goldenMbcapIBytesRoundTrip() {
        DecodeResult result = FLOATS.decode(GOLDEN_MBCAP_I);
        assertThat(result).isInstanceOf(DecodeResult.Decoded.class);
        Beacon b = ((DecodeResult.Decoded) result).beacon();
        assertThat(b.senderId()).isEqualTo(0xB827EB123456L);
        assertThat(b.event()).isEqualTo(65535);
        assertThat(b.state()).isEqualTo(ProtocolState.GO_ON_PLEASE);
        assertThat(b.landing()).isTrue();
        assertThat(b.idAvoiding()).isEqualTo(Beacon.NO_UAV);
        assertThat(b.points()).containsExactly(new UtmPoint(725000.5, 4372000.0, 12.5));
        assertThat(FLOATS.encode(b)).isEqualTo(GOLDEN_MBCAP_I);
    }

    @Test
    void floatPointsLoseUtmPrecisionAsMbcapIDid() {
        Beacon precise = GOLDEN_BEACON;
        Beacon back = ((DecodeResult.Decoded) FLOATS.decode(FLOATS.encode(precise))).beacon();
        // A float32 northing near 4.37e6 m is a multiple of 0.5 m.
        assertThat(back.points().get(0).y()).isEqualTo(4372000.0);
    }

    @Test
    void patchRewritesOnlyTheResendFields() {
        byte[] bytes = DOUBLES.encode(GOLDEN_BEACON);
        BeaconCodec.patch(bytes, 4, ProtocolState.GO_ON_PLEASE, true, 7, 350_000_000L);
        Beacon patched = ((DecodeResult.Decoded) DOUBLES.decode(bytes)).beacon();
        assertThat(patched).isEqualTo(new Beacon(2, 4, ProtocolState.GO_ON_PLEASE, true, 7,
                10.0f, 2.5f, 350_000_000L, GOLDEN_BEACON.points()));
    }

    @Test
    void aResendDiffersOnlyInItsAge() {
        byte[] bytes = DOUBLES.encode(GOLDEN_BEACON);
        byte[] resend = bytes.clone();
        BeaconCodec.patch(resend, GOLDEN_BEACON.event(), GOLDEN_BEACON.state(),
                GOLDEN_BEACON.landing(), GOLDEN_BEACON.idAvoiding(), 999_000_000L);
        assertThat(BeaconCodec.sameButAge(bytes, bytes.length, resend, resend.length)).isTrue();
        byte[] otherState = bytes.clone();
        BeaconCodec.patch(otherState, GOLDEN_BEACON.event(), ProtocolState.NORMAL,
                GOLDEN_BEACON.landing(), GOLDEN_BEACON.idAvoiding(), GOLDEN_BEACON.ageNanos());
        assertThat(BeaconCodec.sameButAge(bytes, bytes.length, otherState, otherState.length))
                .isFalse();
        byte[] otherPoint = bytes.clone();
        otherPoint[otherPoint.length - 1] ^= 1;
        assertThat(BeaconCodec.sameButAge(bytes, bytes.length, otherPoint, otherPoint.length))
                .isFalse();
        assertThat(BeaconCodec.sameButAge(bytes, bytes.length, resend, resend.length - 1))
                .isFalse();
    }

    @Test
    void theAgeIsReadWithoutDecodingAndFollowsAPatch() {
        byte[] bytes = DOUBLES.encode(GOLDEN_BEACON);
        assertThat(BeaconCodec.peekAgeNanos(bytes, 0, bytes.length))
                .isEqualTo(GOLDEN_BEACON.ageNanos());
        BeaconCodec.patch(bytes, 4, ProtocolState.GO_ON_PLEASE, true, 7, 350_000_000L);
        assertThat(BeaconCodec.peekAgeNanos(bytes, 0, bytes.length)).isEqualTo(350_000_000L);
        byte[] framed = new byte[bytes.length + 5];
        System.arraycopy(bytes, 0, framed, 5, bytes.length);
        assertThat(BeaconCodec.peekAgeNanos(framed, 5, bytes.length)).isEqualTo(350_000_000L);
        assertThat(BeaconCodec.peekAgeNanos(bytes, 0, BeaconCodec.HEADER_BYTES - 1))
                .isEqualTo(-1);
    }

    @ParameterizedTest(name = "{0} points -> {1} bytes (MBCAP-e), {2} bytes (MBCAP-i)")
    @CsvSource({"0, 40, 40", "1, 64, 52", "12, 328, 184", "17, 448, 244", "50, 1240, 640",
        "59, 1456, 748"})
    void sizesFollowFigure3(int points, int doubleBytes, int floatBytes) {
        assertThat(DOUBLES.size(points)).isEqualTo(doubleBytes);
        assertThat(FLOATS.size(points)).isEqualTo(floatBytes);
        assertThat(DOUBLES.size(Beacon.MAX_POINTS)).isLessThanOrEqualTo(
                BeaconCodec.MAX_DATAGRAM_BYTES);
    }

    @Test
    void rejectsFewerThanFortyBytes() {
        assertRejected(DOUBLES.decode(new byte[39]), RejectReason.TOO_SHORT);
        assertRejected(DOUBLES.decode(new byte[0]), RejectReason.TOO_SHORT);
    }

    @Test
    void rejectsMoreThanFiftyNinePoints() {
        byte[] bytes = new byte[40 + 60 * 24];
        le(bytes).putShort(38, (short) 60);
        assertRejected(DOUBLES.decode(bytes), RejectReason.BAD_POINT_COUNT);
    }

    @Test
    void rejectsANegativePointCount() {
        byte[] bytes = new byte[40];
        le(bytes).putShort(38, (short) -1);
        assertRejected(DOUBLES.decode(bytes), RejectReason.BAD_POINT_COUNT);
    }

    @Test
    void rejectsACountThatDoesNotMatchTheLength() {
        byte[] truncated = java.util.Arrays.copyOf(GOLDEN_MBCAP_E, GOLDEN_MBCAP_E.length - 1);
        assertRejected(DOUBLES.decode(truncated), RejectReason.LENGTH_MISMATCH);
        byte[] longer = java.util.Arrays.copyOf(GOLDEN_MBCAP_E, GOLDEN_MBCAP_E.length + 24);
        assertRejected(DOUBLES.decode(longer), RejectReason.LENGTH_MISMATCH);
        // MBCAP-e bytes read as MBCAP-i: 2 points need 64 bytes, not 88.
        assertRejected(FLOATS.decode(GOLDEN_MBCAP_E), RejectReason.LENGTH_MISMATCH);
    }

    @Test
    void rejectsAnUnknownState() {
        byte[] bytes = GOLDEN_MBCAP_E.clone();
        le(bytes).putShort(10, (short) 6);
        assertRejected(DOUBLES.decode(bytes), RejectReason.UNKNOWN_STATE);
        le(bytes).putShort(10, (short) -1);
        assertRejected(DOUBLES.decode(bytes), RejectReason.UNKNOWN_STATE);
    }

    @Test
    void rejectsALandingFlagOtherThanZeroOrOne() {
        byte[] bytes = GOLDEN_MBCAP_E.clone();
        le(bytes).putShort(12, (short) 2);
        assertRejected(DOUBLES.decode(bytes), RejectReason.BAD_LANDING_FLAG);
    }

    @ParameterizedTest(name = "{0} at offset {1}")
    @CsvSource({"NaN planned speed, 22", "NaN speed, 26"})
    void rejectsNanSpeeds(String what, int offset) {
        byte[] bytes = GOLDEN_MBCAP_E.clone();
        le(bytes).putFloat(offset, Float.NaN);
        assertRejected(DOUBLES.decode(bytes), RejectReason.NOT_FINITE);
        le(bytes).putFloat(offset, Float.POSITIVE_INFINITY);
        assertRejected(DOUBLES.decode(bytes), RejectReason.NOT_FINITE);
    }

    @ParameterizedTest(name = "coordinate at offset {0}")
    @CsvSource({"40", "48", "56", "64", "72", "80"})
    void rejectsNanOrInfiniteCoordinates(int offset) {
        byte[] bytes = GOLDEN_MBCAP_E.clone();
        le(bytes).putDouble(offset, Double.NaN);
        assertRejected(DOUBLES.decode(bytes), RejectReason.NOT_FINITE);
        le(bytes).putDouble(offset, Double.NEGATIVE_INFINITY);
        assertRejected(DOUBLES.decode(bytes), RejectReason.NOT_FINITE);
    }

    @Test
    void rejectsNegativeSpeedsAndAges() {
        byte[] bytes = GOLDEN_MBCAP_E.clone();
        le(bytes).putFloat(26, -0.5f);
        assertRejected(DOUBLES.decode(bytes), RejectReason.NEGATIVE_SPEED);
        bytes = GOLDEN_MBCAP_E.clone();
        le(bytes).putFloat(22, -10f);
        assertRejected(DOUBLES.decode(bytes), RejectReason.NEGATIVE_SPEED);
        bytes = GOLDEN_MBCAP_E.clone();
        le(bytes).putLong(30, -1);
        assertRejected(DOUBLES.decode(bytes), RejectReason.NEGATIVE_AGE);
    }

    @Test
    void decodesARangeInsideALargerBuffer() {
        byte[] framed = new byte[GOLDEN_MBCAP_E.length + 10];
        System.arraycopy(GOLDEN_MBCAP_E, 0, framed, 5, GOLDEN_MBCAP_E.length);
        assertThat(DOUBLES.decode(framed, 5, GOLDEN_MBCAP_E.length))
                .isEqualTo(new DecodeResult.Decoded(GOLDEN_BEACON));
    }

    @Test
    void eventsCompareModuloTwoToTheSixteen() {
        assertThat(Beacon.isNewerEvent(4, 3)).isTrue();
        assertThat(Beacon.isNewerEvent(3, 3)).isFalse();
        assertThat(Beacon.isNewerEvent(0, 65535)).isTrue();
        assertThat(Beacon.isNewerEvent(65535, 0)).isFalse();
    }

    private static ByteBuffer le(byte[] bytes) {
        return ByteBuffer.wrap(bytes).order(ByteOrder.LITTLE_ENDIAN);
    }

    private static void assertRejected(DecodeResult result, RejectReason reason) {
        assertThat(result).isInstanceOfSatisfying(DecodeResult.Rejected.class,
                r -> assertThat(r.reason()).isEqualTo(reason));
    }
}
