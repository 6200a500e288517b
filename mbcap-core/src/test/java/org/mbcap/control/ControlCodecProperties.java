package org.mbcap.control;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.control.Messages.KEY;

import java.util.Arrays;
import java.util.Optional;
import java.util.OptionalDouble;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.Size;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.protocol.ProtocolActivity;

/**
 * Properties of the control codec: every message round-trips; no byte string makes the
 * decoder throw; under a key, random bytes, truncations and any single changed byte of a
 * signed message are dropped.
 */
class ControlCodecProperties {

    private static final ControlCodec SIGNED = new ControlCodec(ControlSecurity.signed(KEY));
    private static final ControlCodec INSECURE = new ControlCodec(ControlSecurity.insecure());

    @Property(tries = 300)
    void everyMessageRoundTrips(@ForAll("envelopes") Envelope e) {
        assertThat(((ControlDecode.Decoded) SIGNED.decode(SIGNED.encode(e))).envelope())
                .isEqualTo(e);
        assertThat(((ControlDecode.Decoded) INSECURE.decode(INSECURE.encode(e))).envelope())
                .isEqualTo(e);
    }

    @Property(tries = 300)
    void randomBytesNeverThrowAndNeverPassTheKey(@ForAll @Size(max = 600) byte[] junk) {
        assertThat(SIGNED.decode(junk)).isInstanceOf(ControlDecode.Rejected.class);
        assertThat(INSECURE.decode(junk)).isNotNull();
    }

    @Property(tries = 300)
    void randomBodiesBehindAValidHeaderNeverThrow(@ForAll("envelopes") Envelope e,
            @ForAll @Size(max = 120) byte[] body) {
        byte[] b = INSECURE.encode(e);
        byte[] c = Arrays.copyOf(b, ControlCodec.HEADER_BYTES + body.length);
        System.arraycopy(body, 0, c, ControlCodec.HEADER_BYTES, body.length);
        c[33] = (byte) body.length;
        c[34] = 0;
        ControlDecode d = INSECURE.decode(c);
        assertThat(d).isNotNull();
    }

    @Property(tries = 300)
    void anySingleChangedByteOfASignedMessageIsDropped(@ForAll("envelopes") Envelope e,
            @ForAll @IntRange(min = 0, max = 10_000) int where,
            @ForAll @IntRange(min = 1, max = 255) int flip) {
        byte[] b = SIGNED.encode(e);
        int i = where % b.length;
        b[i] = (byte) (b[i] ^ flip);
        assertThat(SIGNED.decode(b)).isInstanceOf(ControlDecode.Rejected.class);
    }

    @Property(tries = 300)
    void everyTruncationIsDropped(@ForAll("envelopes") Envelope e,
            @ForAll @IntRange(min = 0, max = 10_000) int cut) {
        byte[] b = SIGNED.encode(e);
        byte[] shorter = Arrays.copyOf(b, cut % b.length);
        assertThat(SIGNED.decode(shorter)).isInstanceOf(ControlDecode.Rejected.class);
        assertThat(INSECURE.decode(Arrays.copyOf(INSECURE.encode(e), cut
                % INSECURE.encode(e).length))).isInstanceOf(ControlDecode.Rejected.class);
    }

    @Provide
    Arbitrary<Envelope> envelopes() {
        Arbitrary<ControlMessage> message = Arbitraries.oneOf(statuses(), commands(), acks());
        return Combinators.combine(Arbitraries.longs(), Arbitraries.longs().greaterOrEqual(1),
                Arbitraries.longs(), message).as(Envelope::new);
    }

    private static Arbitrary<String> text(int maxChars) {
        return Arbitraries.strings().withCharRange(' ', '~').withChars("éñ°ü")
                .ofMaxLength(maxChars);
    }

    private static Arbitrary<ControlMessage> commands() {
        Arbitrary<Target> target = Arbitraries.oneOf(Arbitraries.just(Target.everyUav()),
                Arbitraries.longs().map(Target::uav));
        return Combinators.combine(Arbitraries.longs(), Arbitraries.of(Action.class), target)
                .as(Command::new);
    }

    private static Arbitrary<ControlMessage> acks() {
        return Combinators.combine(Arbitraries.longs(), Arbitraries.longs(),
                Arbitraries.of(Action.class), Arbitraries.of(Outcome.class),
                Arbitraries.of(NodeState.class), text(60)).as(Ack::new);
    }

    private static Arbitrary<ControlMessage> statuses() {
        Arbitrary<Optional<ProtocolView>> protocol = Combinators.combine(
                Arbitraries.of(ProtocolActivity.class), Arbitraries.of(ProtocolState.class),
                Arbitraries.longs(), Arbitraries.integers().between(0, 0xFFFF))
                .as(ProtocolView::new).optional();
        Arbitrary<Optional<UtmPoint>> position = Combinators.combine(
                Arbitraries.doubles().between(0, 1e6), Arbitraries.doubles().between(0, 1e7),
                Arbitraries.doubles().between(-100, 500)).as(UtmPoint::new).optional();
        Arbitrary<Double> speed = Arbitraries.floats().between(0, 40).map(f -> (double) f);
        Arbitrary<OptionalDouble> battery = Arbitraries.floats().between(0, 1)
                .map(f -> (double) f).optional().map(o -> o.map(OptionalDouble::of)
                        .orElse(OptionalDouble.empty()));
        Arbitrary<FlightMode> mode = Arbitraries.of(FlightMode.class);
        Arbitrary<Integer> u16 = Arbitraries.integers().between(0, 0xFFFF);
        Arbitrary<Optional<UtmProjection>> plane = Combinators.combine(
                Arbitraries.integers().between(1, 60), Arbitraries.of(true, false))
                .as(UtmProjection::of).optional();
        return Combinators.combine(Arbitraries.of(NodeState.class), protocol, mode,
                Arbitraries.of(true, false), position, speed, battery, u16)
                .flatAs((state, p, m, armed, pos, v, bat, peers) -> Combinators.combine(u16,
                        Arbitraries.longs().between(0, 0xFFFF_FFFFL), text(15), text(15), plane,
                        Arbitraries.of(true, false))
                        .as((seq, dropped, sw, name, zone, logFailing) -> new StatusReport(state,
                                p, m, armed, pos, zone, v, bat, peers, seq, dropped, sw, name,
                                logFailing)));
    }
}
