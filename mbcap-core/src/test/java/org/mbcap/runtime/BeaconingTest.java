package org.mbcap.runtime;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.DecodeResult;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.copter.FlightMode;
import org.mbcap.copter.Telemetry;
import org.mbcap.geo.UtmPoint;
import org.mbcap.mission.FlightPlan;
import org.mbcap.mission.PlanWaypoint;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.protocol.MotionTracker;
import org.mbcap.protocol.ProtocolStatus;

/** Reference §2.2: the sending schedule. */
class BeaconingTest {

    private static final long MS = 1_000_000L;
    private static final MbcapParams E = MbcapParams.MBCAP_E;
    private static final BeaconCodec CODEC = new BeaconCodec(E.pointEncoding());
    private static final FlightPlan PLAN = new FlightPlan(List.of(
            new PlanWaypoint(1, new UtmPoint(0, 0, 30)),
            new PlanWaypoint(2, new UtmPoint(2000, 0, 30))), 2);

    private final List<Beacon> sent = new ArrayList<>();
    private final MotionTracker motion = new MotionTracker();
    private final AtomicReference<ProtocolStatus> status =
            new AtomicReference<>(ProtocolStatus.INITIAL);
    private final Beaconing beaconing = new Beaconing(7, E, PLAN, 10, motion::current, status::get,
            (data, off, len) -> sent.add(((DecodeResult.Decoded) CODEC.decode(data, off, len))
                    .beacon()));

    private void fly(long t, double x) {
        motion.update(new Telemetry(t, new UtmPoint(x, 0, 30), 10, 0, Math.PI / 2,
                FlightMode.AUTO, true, 1, OptionalDouble.empty()));
    }

    @Test
    void sendsNothingBeforeThereIsAPosition() {
        beaconing.step(0);
        assertThat(sent).isEmpty();
        assertThat(beaconing.ownPrediction()).isEmpty();
    }

    @Test
    void rebuildsEveryFifthBeaconAndResendsWithAFreshAge() {
        fly(0, 100);
        for (int i = 0; i < 5; i++) {
            beaconing.step(i * 200 * MS);
            fly(i * 200 * MS + 100 * MS, 101 + i);  // telemetry moves on meanwhile
        }
        beaconing.step(1000 * MS);
        assertThat(sent).hasSize(6);
        for (int i = 0; i < 5; i++) {
            assertThat(sent.get(i).points()).isEqualTo(sent.get(0).points());
            assertThat(sent.get(i).ageNanos()).isEqualTo(i * 200 * MS);
        }
        // The 6th beacon is a new prediction from the newest telemetry (t = 900 ms, x = 105).
        assertThat(sent.get(5).points().get(0).x()).isEqualTo(105);
        assertThat(sent.get(5).ageNanos()).isEqualTo(100 * MS);
        assertThat(beaconing.stats().rebuilt()).isEqualTo(2);
        assertThat(beaconing.stats().minBytes()).isEqualTo(328);
    }

    @Test
    void rebuildsAtOnceWhenTheStateChanges() {
        fly(0, 100);
        beaconing.step(0);
        status.set(new ProtocolStatus(ProtocolState.STAND_STILL, 0, 3, Optional.empty(),
                Optional.empty(), true));
        beaconing.step(200 * MS);
        Beacon b = sent.get(1);
        assertThat(b.state()).isEqualTo(ProtocolState.STAND_STILL);
        assertThat(b.idAvoiding()).isEqualTo(3);
        // Stand still: the position and the remaining waypoint.
        assertThat(b.points()).containsExactly(new UtmPoint(100, 0, 30),
                new UtmPoint(2000, 0, 30));
        assertThat(beaconing.ownPrediction()).hasValueSatisfying(
                p -> assertThat(p.builtIn()).isEqualTo(ProtocolState.STAND_STILL));
    }

    @Test
    void resendsCarryTheCurrentIdAvoidingAndLandingFlag() {
        fly(0, 100);
        beaconing.step(0);
        status.set(new ProtocolStatus(ProtocolState.NORMAL, 4, 9, Optional.empty(),
                Optional.empty(), true));
        motion.update(new Telemetry(100 * MS, new UtmPoint(101, 0, 30), 10, 0, 0,
                FlightMode.LAND, true, 1, OptionalDouble.empty()));
        beaconing.step(200 * MS);
        assertThat(sent.get(1).idAvoiding()).isEqualTo(9);
        assertThat(sent.get(1).event()).isEqualTo(4);
        assertThat(sent.get(1).landing()).isTrue();
        assertThat(sent.get(1).points()).isEqualTo(sent.get(0).points());
    }

    @Test
    void aSendFailureIsCountedAndTheNextPeriodTriesAgain() {
        int[] calls = {0};
        Beaconing failing = new Beaconing(7, E, PLAN, 10, motion::current, status::get,
                (data, off, len) -> {
                    if (calls[0]++ == 0) {
                        throw new java.io.IOException("network is unreachable");
                    }
                });
        fly(0, 100);
        failing.step(0);
        failing.step(200 * MS);
        assertThat(failing.stats().sendErrors()).isEqualTo(1);
        assertThat(failing.stats().sent()).isEqualTo(1);
    }
}
