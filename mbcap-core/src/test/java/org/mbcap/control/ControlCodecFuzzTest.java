package org.mbcap.control;

import static org.assertj.core.api.Assertions.assertThat;

import com.code_intelligence.jazzer.junit.FuzzTest;

/**
 * Coverage-guided fuzzing of the control message decoder (issue 7): for any datagram, both
 * the insecure decoder (which reaches every body parser) and the signed one return a message
 * or a typed drop reason and never throw; an accepted message encodes again to a datagram that
 * decodes to the very same message, and the signed decoder accepts nothing a stranger without
 * the key could have made.
 */
class ControlCodecFuzzTest {

    private static final ControlCodec INSECURE = new ControlCodec(ControlSecurity.insecure());
    private static final ControlCodec SIGNED = new ControlCodec(ControlSecurity.signed(
            FleetKey.of(new byte[FleetKey.BYTES])));

    @FuzzTest
    void anyDatagramDecodesOrIsDroppedWithAReason(byte[] datagram) {
        ControlDecode open = INSECURE.decode(datagram);
        if (open instanceof ControlDecode.Decoded d) {
            Envelope e = d.envelope();
            ControlDecode again = INSECURE.decode(INSECURE.encode(e));
            assertThat(again).isInstanceOfSatisfying(ControlDecode.Decoded.class,
                    x -> assertThat(x.envelope()).isEqualTo(e));
        } else {
            ControlDecode.Rejected r = (ControlDecode.Rejected) open;
            assertThat(r.reason()).isNotNull();
            assertThat(r.detail()).isNotBlank();
        }
        ControlDecode signed = SIGNED.decode(datagram);
        if (signed instanceof ControlDecode.Decoded d) {
            assertThat(d.authenticated()).isTrue();
        }
    }
}
