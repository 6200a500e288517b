package org.mbcap.beacon;

import static org.assertj.core.api.Assertions.assertThat;

import com.code_intelligence.jazzer.junit.FuzzTest;

/**
 * Coverage-guided fuzzing of the beacon decoder (issue 7): whatever arrives on the air, decoding
 * returns a beacon or a typed rejection and never throws, and a beacon it accepts encodes back
 * to exactly the bytes it came from, so nothing is silently altered on the way in.
 *
 * <p>In the normal suite this runs its seed corpus ({@code BeaconCodecFuzzTestInputs}) and a
 * few seconds of fuzzing; {@code ./mvnw -Pfuzz} runs it as long as asked (docs/fuzzing.md).
 */
class BeaconCodecFuzzTest {

    private static final BeaconCodec DOUBLE = new BeaconCodec(PointEncoding.DOUBLE);
    private static final BeaconCodec FLOAT = new BeaconCodec(PointEncoding.FLOAT);
    private static final BeaconVerifier VERIFIER = new BeaconVerifier(DOUBLE, java.util.List.of(
            BeaconKey.derive(1, new byte[32])), true);

    @FuzzTest
    void decodingNeverThrowsAndAcceptedBeaconsRoundTrip(byte[] datagram) {
        // The authentication check never throws either, and never admits an unsigned datagram.
        RejectReason refused = VERIFIER.check(datagram, 0, datagram.length);
        if (refused == null) {
            assertThat(VERIFIER.beaconLength()).isBetween(0, datagram.length);
        }
        for (BeaconCodec codec : new BeaconCodec[] {DOUBLE, FLOAT}) {
            DecodeResult result = codec.decode(datagram);
            if (result instanceof DecodeResult.Decoded decoded) {
                byte[] encoded = codec.encode(decoded.beacon());
                if (encoded.length == datagram.length) {
                    assertThat(encoded).isEqualTo(datagram);
                } else {
                    // An authentication trailer was skipped: the beacon is everything before it.
                    assertThat(datagram.length).isEqualTo(encoded.length + BeaconTrailer.BYTES);
                    assertThat(java.util.Arrays.copyOf(datagram, encoded.length))
                            .isEqualTo(encoded);
                }
            } else {
                DecodeResult.Rejected rejected = (DecodeResult.Rejected) result;
                assertThat(rejected.reason()).isNotNull();
                assertThat(rejected.detail()).isNotBlank();
            }
        }
    }
}
