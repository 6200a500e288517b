package org.mbcap.control;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.control.Messages.KEY;
import static org.mbcap.control.Messages.NOW;
import static org.mbcap.control.Messages.OTHER_KEY;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.HexFormat;
import java.util.List;
import java.util.Optional;
import java.util.OptionalDouble;
import org.junit.jupiter.api.Test;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmProjection;

/** The control wire format of docs/protocol.md: layout, round trips, and every drop reason. */
class ControlCodecTest {

    private static final ControlCodec SIGNED = new ControlCodec(ControlSecurity.signed(KEY));
    private static final ControlCodec INSECURE = new ControlCodec(ControlSecurity.insecure());

    private static Envelope decoded(ControlCodec codec, byte[] bytes) {
        ControlDecode d = codec.decode(bytes);
        assertThat(d).isInstanceOf(ControlDecode.Decoded.class);
        return ((ControlDecode.Decoded) d).envelope();
    }

    private static void checkRejected(ControlCodec codec, byte[] bytes, DropReason reason) {
        ControlDecode d = codec.decode(bytes);
        assertThat(d).isInstanceOf(ControlDecode.Rejected.class);
        assertThat(((ControlDecode.Rejected) d).reason()).isEqualTo(reason);
        assertThat(((ControlDecode.Rejected) d).detail()).isNotBlank();
    }

    @Test
    void aSignedCommandIsLaidOutAsDocumented() {
        Envelope e = Messages.command(0x0102030405060708L, 9, NOW, Action.LAND,
                Target.everyUav());
        byte[] b = SIGNED.encode(e);
        assertThat(b).hasSize(35 + 18 + 32);
        ByteBuffer buf = ByteBuffer.wrap(b).order(ByteOrder.LITTLE_ENDIAN);
        assertThat(new String(b, 0, 2, java.nio.charset.StandardCharsets.US_ASCII))
                .isEqualTo("MC");
        assertThat(b[2]).isEqualTo((byte) 2);           // version
        assertThat(b[3]).isEqualTo((byte) 2);           // command
        assertThat(b[4]).isEqualTo((byte) 1);           // signed
        assertThat(buf.getInt(5)).isEqualTo(KEY.id());
        assertThat(buf.getLong(9)).isEqualTo(0x0102030405060708L);
        assertThat(b[9]).isEqualTo((byte) 0x08);        // little-endian
        assertThat(buf.getLong(17)).isEqualTo(9);
        assertThat(buf.getLong(25)).isEqualTo(NOW);
        assertThat(buf.getShort(33)).isEqualTo((short) 18);
        assertThat(buf.getLong(35)).isEqualTo(77);      // request id
        assertThat(b[43]).isEqualTo((byte) 5);          // land
        assertThat(b[44]).isEqualTo((byte) 1);          // all
        byte[] mac = KEY.mac(b, 0, 35 + 18);
        assertThat(java.util.Arrays.copyOfRange(b, 53, 85)).isEqualTo(mac);
    }

    @Test
    void anUnsignedCommandHasNoTrailerAndAZeroKeyId() {
        byte[] b = INSECURE.encode(Messages.command(1, 1, NOW, Action.HOLD, Target.uav(4)));
        assertThat(b).hasSize(35 + 18);
        assertThat(b[4]).isZero();
        assertThat(ByteBuffer.wrap(b).order(ByteOrder.LITTLE_ENDIAN).getInt(5)).isZero();
        assertThat(HexFormat.of().formatHex(b, 35, 53)).isEqualTo(
                "4d00000000000000" + "03" + "00" + "0400000000000000");
    }

    @Test
    void everyKindRoundTripsSignedAndInsecure() {
        for (Envelope e : List.of(Messages.statusFrom(3, 1), Messages.ack(),
                Messages.command(5, 2, NOW, Action.RECOVER, Target.uav(2)))) {
            assertThat(decoded(SIGNED, SIGNED.encode(e))).isEqualTo(e);
            assertThat(decoded(INSECURE, INSECURE.encode(e))).isEqualTo(e);
            // An insecure receiver takes signed messages too, unchecked.
            assertThat(decoded(INSECURE, SIGNED.encode(e))).isEqualTo(e);
        }
    }

    @Test
    void aStatusWithoutProtocolPositionOrBatteryRoundTrips() {
        StatusReport s = new StatusReport(NodeState.CONFIGURING, Optional.empty(),
                FlightMode.UNKNOWN, false, Optional.empty(), 0, OptionalDouble.empty(), 0, 0,
                4_000_000_000L, "", "none");
        Envelope e = new Envelope(1, 1, NOW, s);
        assertThat(decoded(SIGNED, SIGNED.encode(e))).isEqualTo(e);
    }

    @Test
    void aDecodedSignedMessageIsAuthenticatedAndAnInsecureOneIsNot() {
        byte[] b = SIGNED.encode(Messages.ack());
        assertThat(((ControlDecode.Decoded) SIGNED.decode(b)).authenticated()).isTrue();
        assertThat(((ControlDecode.Decoded) INSECURE.decode(b)).authenticated()).isFalse();
    }

    @Test
    void everyDropReasonOfTheHeaderAndSignature() {
        byte[] good = SIGNED.encode(Messages.ack());
        checkRejected(SIGNED, new byte[10], DropReason.TOO_SHORT);
        checkRejected(SIGNED, new byte[ControlProtocol.MAX_DATAGRAM_BYTES + 1],
                DropReason.OVERSIZED);
        checkRejected(SIGNED, with(good, 0, 'X'), DropReason.BAD_MAGIC);
        checkRejected(SIGNED, with(good, 2, 1), DropReason.UNKNOWN_VERSION);
        checkRejected(SIGNED, with(good, 3, 9), DropReason.UNKNOWN_TYPE);
        checkRejected(SIGNED, with(good, 4, 3), DropReason.BAD_HEADER);
        checkRejected(SIGNED, java.util.Arrays.copyOf(good, good.length - 1),
                DropReason.BAD_HEADER);
        checkRejected(SIGNED, INSECURE.encode(Messages.ack()), DropReason.UNSIGNED);
        checkRejected(SIGNED, new ControlCodec(ControlSecurity.signed(OTHER_KEY))
                .encode(Messages.ack()), DropReason.WRONG_KEY);
        checkRejected(SIGNED, with(good, 40, good[40] ^ 1), DropReason.BAD_SIGNATURE);
        checkRejected(SIGNED, with(good, good.length - 1, good[good.length - 1] ^ 1),
                DropReason.BAD_SIGNATURE);
    }

    @Test
    void malformedBodiesAreDroppedOnlyAfterTheSignatureChecks() {
        // Bodies that break the format, re-signed so they reach the body checks.
        Envelope e = Messages.command(1, 1, NOW, Action.LAND, Target.uav(3));
        byte[] b = INSECURE.encode(e);
        checkRejected(INSECURE, with(b, 43, 99), DropReason.MALFORMED);    // action
        checkRejected(INSECURE, with(b, 44, 2), DropReason.MALFORMED);     // target kind
        checkRejected(INSECURE, with(b, 44, 1), DropReason.MALFORMED);     // all with an id
        byte[] zeroCounter = b.clone();
        ByteBuffer.wrap(zeroCounter).order(ByteOrder.LITTLE_ENDIAN).putLong(17, 0);
        checkRejected(INSECURE, zeroCounter, DropReason.MALFORMED);

        byte[] s = INSECURE.encode(Messages.statusFrom(1, 1));
        checkRejected(INSECURE, with(s, 35, 6), DropReason.MALFORMED);     // node state
        checkRejected(INSECURE, with(s, 36, 4), DropReason.MALFORMED);     // activity
        checkRejected(INSECURE, with(s, 37, 6), DropReason.MALFORMED);     // protocol state
        checkRejected(INSECURE, with(s, 38, 16), DropReason.MALFORMED);    // flags
        byte[] nanSpeed = s.clone();
        ByteBuffer.wrap(nanSpeed).order(ByteOrder.LITTLE_ENDIAN).putFloat(35 + 40, Float.NaN);
        checkRejected(INSECURE, nanSpeed, DropReason.MALFORMED);
        byte[] badUtf8 = s.clone();
        badUtf8[35 + 58] = (byte) 0xFF;                                    // in "0.1.0"
        checkRejected(INSECURE, badUtf8, DropReason.MALFORMED);
        byte[] longText = s.clone();
        longText[35 + 57] = (byte) 200;                                    // past the body
        checkRejected(INSECURE, longText, DropReason.MALFORMED);
        byte[] badZone = s.clone();
        badZone[35 + 56] = (byte) 61;                                      // zone 1-60 or 101-160
        checkRejected(INSECURE, badZone, DropReason.MALFORMED);
        longText = s.clone();
        longText[35 + 57] = (byte) 200;
        checkRejected(INSECURE, longText, DropReason.MALFORMED);

        byte[] a = INSECURE.encode(Messages.ack());
        checkRejected(INSECURE, with(a, 35 + 17, 7), DropReason.MALFORMED); // outcome
    }

    @Test
    void aStatusNamesItsUtmZoneSoItsPositionReadsAsLatitudeAndLongitude() {
        StatusReport sent = Messages.status();
        byte[] b = INSECURE.encode(new Envelope(1, 1, NOW, sent));
        assertThat(b[35 + 56]).isEqualTo((byte) 30);
        StatusReport got = (StatusReport) ((ControlDecode.Decoded) INSECURE.decode(b))
                .envelope().message();
        assertThat(got.plane()).contains(UtmProjection.of(30, true));
        GeoPoint at = got.geoPosition().orElseThrow();
        GeoPoint expected = UtmProjection.of(30, true).toGeo(sent.position().orElseThrow());
        assertThat(at.latitudeDeg()).isEqualTo(expected.latitudeDeg());
        assertThat(at.longitudeDeg()).isEqualTo(expected.longitudeDeg());
        assertThat(at.altitude()).isEqualTo(10);
        StatusReport south = new StatusReport(sent.state(), sent.protocol(), sent.mode(),
                sent.armed(), sent.position(), Optional.of(UtmProjection.of(55, false)),
                sent.speed(), sent.battery(), sent.peersHeard(), sent.missionSeq(),
                sent.dropped(), sent.software(), sent.protocolName(), sent.logFailing());
        byte[] s = INSECURE.encode(new Envelope(1, 1, NOW, south));
        assertThat(s[35 + 56] & 0xFF).isEqualTo(155);
        assertThat(((StatusReport) ((ControlDecode.Decoded) INSECURE.decode(s)).envelope()
                .message()).plane()).contains(UtmProjection.of(55, false));
    }

    @Test
    void anEncodedStatusFitsWellWithinTheLimit() {
        int n = SIGNED.encode(Messages.statusFrom(1, 1)).length;
        assertThat(n).isEqualTo(35 + 57 + 1 + 5 + 1 + 7 + 32);
        assertThat(n).isLessThan(ControlProtocol.MAX_DATAGRAM_BYTES / 2);
    }

    @Test
    void peekTellsTheKindOfAWellFormedHeaderOnly() {
        byte[] b = SIGNED.encode(Messages.ack());
        assertThat(ControlCodec.peekType(b, 0, b.length)).contains(MessageType.ACK);
        assertThat(ControlCodec.peekType(with(b, 2, 7), 0, b.length)).isEmpty();
        assertThat(ControlCodec.peekType(b, 0, 10)).isEmpty();
    }

    private static byte[] with(byte[] b, int index, int value) {
        byte[] c = b.clone();
        c[index] = (byte) value;
        return c;
    }
}
