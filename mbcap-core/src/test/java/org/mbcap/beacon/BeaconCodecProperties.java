package org.mbcap.beacon;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.Size;
import org.mbcap.geo.UtmPoint;

/** Properties of the wire format over arbitrary beacons and arbitrary bytes. */
class BeaconCodecProperties {

    private static final BeaconCodec DOUBLES = new BeaconCodec(PointEncoding.DOUBLE);
    private static final BeaconCodec FLOATS = new BeaconCodec(PointEncoding.FLOAT);

    @Property(tries = 2000)
    void mbcapEBeaconsRoundTripExactly(@ForAll("beacons") Beacon beacon) {
        byte[] bytes = DOUBLES.encode(beacon);
        assertThat(bytes).hasSize(40 + 24 * beacon.points().size());
        assertThat(DOUBLES.decode(bytes)).isEqualTo(new DecodeResult.Decoded(beacon));
    }

    @Property(tries = 1000)
    void mbcapIBeaconsRoundTripTheirFloatBytes(@ForAll("beacons") Beacon beacon) {
        byte[] bytes = FLOATS.encode(beacon);
        assertThat(bytes).hasSize(40 + 12 * beacon.points().size());
        DecodeResult decoded = FLOATS.decode(bytes);
        assertThat(decoded).isInstanceOf(DecodeResult.Decoded.class);
        // Points are float32 on the wire: the bytes, not the doubles, round-trip.
        assertThat(FLOATS.encode(((DecodeResult.Decoded) decoded).beacon())).isEqualTo(bytes);
    }

    /** A resend is dated from its age field alone; that field is what the decoder reads. */
    @Property(tries = 1000)
    void thePeekedAgeIsTheDecodedAge(@ForAll("beacons") Beacon beacon) {
        byte[] bytes = DOUBLES.encode(beacon);
        assertThat(BeaconCodec.peekAgeNanos(bytes, 0, bytes.length))
                .isEqualTo(beacon.ageNanos());
    }

    /**
     * The extent a heard beacon carries is exact as a first test of the risk check: whenever
     * one of its points lies strictly inside a box, the beacon may meet that box.
     */
    @Property(tries = 3000)
    void aBeaconMeetsEveryBoxThatHoldsOneOfItsPoints(@ForAll("beacons") Beacon beacon,
            @ForAll("eastings") double x0, @ForAll("northings") double y0,
            @ForAll("widths") double w, @ForAll("widths") double h) {
        HeardBeacon heard = HeardBeacon.received(beacon, beacon.ageNanos());
        boolean inside = beacon.points().stream().anyMatch(p -> p.x() > x0 && p.x() < x0 + w
                && p.y() > y0 && p.y() < y0 + h);
        if (inside) {
            assertThat(heard.mayMeet(x0, x0 + w, y0, y0 + h)).isTrue();
        }
        if (beacon.points().isEmpty()) {
            assertThat(heard.mayMeet(x0, x0 + w, y0, y0 + h)).isFalse();
        }
    }

    @Provide
    Arbitrary<Double> eastings() {
        return Arbitraries.doubles().between(0, 1e6);
    }

    @Provide
    Arbitrary<Double> northings() {
        return Arbitraries.doubles().between(-1e6, 1e7);
    }

    @Provide
    Arbitrary<Double> widths() {
        return Arbitraries.doubles().between(0, 3e6);
    }

    /** The decoder's whole contract: a beacon or a typed reason, never an exception. */
    @Property(tries = 5000)
    void arbitraryBytesDecodeOrAreRejectedWithAReason(
            @ForAll @Size(max = 1600) byte[] bytes) {
        for (BeaconCodec codec : List.of(DOUBLES, FLOATS)) {
            DecodeResult result = codec.decode(bytes);
            if (result instanceof DecodeResult.Rejected r) {
                assertThat(r.reason()).isNotNull();
                assertThat(r.detail()).isNotBlank();
            } else {
                Beacon b = ((DecodeResult.Decoded) result).beacon();
                assertThat(codec.encode(b)).isEqualTo(bytes);
            }
        }
    }

    /** Random header with a plausible length: exercises every check past the length test. */
    @Property(tries = 5000)
    void wellSizedGarbageIsDecodedOrRejectedNeverThrown(@ForAll("wellSized") byte[] bytes) {
        DecodeResult result = DOUBLES.decode(bytes);
        assertThat(result).isNotNull();
        if (result instanceof DecodeResult.Decoded d) {
            assertThat(DOUBLES.encode(d.beacon())).isEqualTo(bytes);
        }
    }

    @Provide
    Arbitrary<byte[]> wellSized() {
        return Arbitraries.integers().between(0, Beacon.MAX_POINTS).flatMap(n ->
                Arbitraries.bytes().array(byte[].class).ofSize(40 + 24 * n).map(b -> {
                    b[38] = n.byteValue();
                    b[39] = 0;
                    return b;
                }));
    }

    @Provide
    Arbitrary<Beacon> beacons() {
        Arbitrary<UtmPoint> point = Combinators.combine(
                Arbitraries.doubles().between(100_000, 900_000),
                Arbitraries.doubles().between(0, 10_000_000),
                Arbitraries.doubles().between(-500, 5_000)).as(UtmPoint::new);
        Arbitrary<List<UtmPoint>> points = point.list().ofMaxSize(Beacon.MAX_POINTS);
        Arbitrary<Long> ids = Arbitraries.longs();
        Arbitrary<Integer> events = Arbitraries.integers().between(0, 0xFFFF);
        Arbitrary<ProtocolState> states = Arbitraries.of(ProtocolState.class);
        Arbitrary<Boolean> landing = Arbitraries.of(true, false);
        Arbitrary<Float> speeds = Arbitraries.floats().between(0, 40);
        Arbitrary<Long> ages = Arbitraries.longs().between(0, 20_000_000_000L);
        return Combinators.combine(ids, events, states, landing, ids, speeds, speeds, ages)
                .as((id, ev, st, land, av, ps, s, age) -> new Object[] {id, ev, st, land, av,
                    ps, s, age})
                .flatMap(h -> points.map(pts -> new Beacon((Long) h[0], (Integer) h[1],
                        (ProtocolState) h[2], (Boolean) h[3], (Long) h[4], (Float) h[5],
                        (Float) h[6], (Long) h[7], pts)));
    }
}
