package org.mbcap.sim.radio;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.tuple;
import static org.mbcap.sim.radio.ChannelFixture.BEACON_AIRTIME;
import static org.mbcap.sim.radio.ChannelFixture.MICROS;
import static org.mbcap.sim.radio.ChannelFixture.MILLIS;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;
import org.mbcap.geo.UtmPoint;
import org.mbcap.sim.engine.Phase;
import org.mbcap.sim.radio.ChannelFixture.Reception;

/** Range, timing, half duplex, collisions and carrier sense, each on a hand-built scene. */
class ChannelTest {

    private static final ChannelConfig DEFAULTS = ChannelConfig.defaults();
    private static final ChannelConfig NO_SENSING = DEFAULTS.withCarrierSense(false);
    private static final long DIFS = DEFAULTS.difsNanos();
    private static final long SLOT = DEFAULTS.slotNanos();

    @Test
    void unrestrictedEveryoneElseReceivesAtTheFramesEndAndTheSenderDoesNotHearItself() {
        ChannelFixture f = new ChannelFixture(DEFAULTS.withRangeModel(RangeModel.UNRESTRICTED),
                1);
        for (long id = 0; id < 5; id++) {
            f.place(id, 50_000.0 * id, -20_000.0 * id); // tens of km apart
        }
        f.beaconAt(2, 10 * MILLIS);
        f.runUntil(100 * MILLIS);
        for (long id : new long[] {0, 1, 3, 4}) {
            assertThat(f.heardBy(id)).extracting(Reception::from, Reception::at)
                    .containsExactly(tuple(2L,
                            10 * MILLIS + BEACON_AIRTIME));
        }
        assertThat(f.heardBy(2)).isEmpty();
        ChannelStats all = f.channel.stats();
        assertThat(all.sent()).isEqualTo(1);
        assertThat(all.received()).isEqualTo(4);
        assertThat(all.offered()).isEqualTo(4);
        assertThat(all.airtimeNanos()).isEqualTo(BEACON_AIRTIME);
    }

    @Test
    void fixedRangeDeliversAt799MetresAndLosesAt801() {
        ChannelFixture f = new ChannelFixture(DEFAULTS, 1);
        f.place(0, 0, 0);
        f.place(1, 799, 0);
        f.place(2, 0, -801);
        f.beaconAt(0, MILLIS);
        f.runUntil(10 * MILLIS);
        assertThat(f.heardBy(1)).hasSize(1);
        assertThat(f.heardBy(2)).isEmpty();
        assertThat(f.stats(1).received()).isEqualTo(1);
        assertThat(f.stats(2).lostOutOfRange()).isEqualTo(1);
        assertThat(f.stats(2).offered()).isEqualTo(1);
    }

    @Test
    void everyReceiverGetsTheSameCopyOfTheSentBytesEvenIfTheSenderReusesItsBuffer() {
        ChannelFixture f = new ChannelFixture(DEFAULTS, 1);
        f.place(0, 0, 0);
        f.place(1, 100, 0);
        f.place(2, 0, 100);
        byte[] buffer = new byte[400];
        for (int i = 0; i < buffer.length; i++) {
            buffer[i] = (byte) (i * 7);
        }
        byte[] expected = Arrays.copyOfRange(buffer, 3, 331);
        f.scheduler.at(MILLIS, Phase.BEACONING, now -> {
            f.radio(0).broadcast(buffer, 3, 328);
            Arrays.fill(buffer, (byte) -1); // the Beaconing task patches its buffer in place
        });
        f.runUntil(10 * MILLIS);
        Reception at1 = f.heardBy(1).get(0);
        Reception at2 = f.heardBy(2).get(0);
        assertThat(at1.length()).isEqualTo(328);
        assertThat(Arrays.copyOf(at1.data(), at1.length())).isEqualTo(expected);
        assertThat(at2.data()).isSameAs(at1.data());
    }

    @Test
    void aReceiverTransmittingDuringAnyPartOfTheFrameLosesIt() {
        ChannelFixture f = new ChannelFixture(NO_SENSING.withCollisionDetection(false), 1);
        f.place(0, 0, 0);
        f.place(1, 100, 0);
        f.beaconAt(0, 0);
        f.beaconAt(1, 200 * MICROS); // overlaps the tail of 0's frame
        f.runUntil(10 * MILLIS);
        assertThat(f.heardBy(0)).isEmpty();
        assertThat(f.heardBy(1)).isEmpty();
        assertThat(f.stats(0).lostWhileSending()).isEqualTo(1);
        assertThat(f.stats(1).lostWhileSending()).isEqualTo(1);
    }

    @Test
    void aReceiverThatStartsSendingJustAsTheFrameEndsStillReceivesIt() {
        ChannelFixture f = new ChannelFixture(NO_SENSING, 1);
        f.place(0, 0, 0);
        f.place(1, 100, 0);
        f.beaconAt(0, 0);
        f.beaconAt(1, BEACON_AIRTIME); // back to back, no overlap
        f.runUntil(10 * MILLIS);
        assertThat(f.heardBy(1)).extracting(Reception::at).containsExactly(BEACON_AIRTIME);
        assertThat(f.heardBy(0)).extracting(Reception::at).containsExactly(2 * BEACON_AIRTIME);
    }

    @Test
    void twoOverlappingFramesAreBothLostAtAThirdUavWithoutCarrierSense() {
        ChannelFixture f = new ChannelFixture(NO_SENSING, 1);
        f.place(0, 0, 0);
        f.place(1, 100, 0);
        f.place(2, 50, 80);
        f.beaconAt(0, 0);
        f.beaconAt(1, 100 * MICROS);
        f.runUntil(10 * MILLIS);
        assertThat(f.heardBy(2)).isEmpty();
        assertThat(f.stats(2).lostToCollision()).isEqualTo(2);
        assertThat(f.stats(0).deferred()).isZero();
        assertThat(f.stats(1).deferred()).isZero();
    }

    @Test
    void withoutCollisionDetectionOverlappingFramesBothArrive() {
        ChannelFixture f = new ChannelFixture(NO_SENSING.withCollisionDetection(false), 1);
        f.place(0, 0, 0);
        f.place(1, 100, 0);
        f.place(2, 50, 80);
        f.beaconAt(0, 0);
        f.beaconAt(1, 100 * MICROS);
        f.runUntil(10 * MILLIS);
        assertThat(f.heardBy(2)).extracting(Reception::from).containsExactly(0L, 1L);
    }

    @Test
    void withCarrierSenseTheSecondSenderDefersAndBothFramesArrive() {
        ChannelFixture f = new ChannelFixture(DEFAULTS, 1);
        f.place(0, 0, 0);
        f.place(1, 100, 0);
        f.place(2, 50, 80);
        f.beaconAt(0, 0);
        f.beaconAt(1, 100 * MICROS);
        f.runUntil(10 * MILLIS);
        List<Reception> at2 = f.heardBy(2);
        assertThat(at2).extracting(Reception::from).containsExactly(0L, 1L);
        // 1 waits for the medium, DIFS, then 0..15 whole backoff slots.
        long waited = at2.get(1).at() - BEACON_AIRTIME - BEACON_AIRTIME - DIFS;
        assertThat(waited).isBetween(0L, 15 * SLOT);
        assertThat(waited % SLOT).isZero();
        assertThat(f.stats(1).deferred()).isEqualTo(1);
        assertThat(f.stats(0).deferred()).isZero();
        assertThat(f.heardBy(0)).hasSize(1);
        assertThat(f.heardBy(1)).hasSize(1);
        assertThat(f.channel.stats().deliveryRatio()).isEqualTo(1.0);
    }

    @Test
    void aFrameOnAMediumIdleForDifsGoesAtOnce() {
        ChannelFixture f = new ChannelFixture(DEFAULTS, 1);
        f.place(0, 0, 0);
        f.place(1, 100, 0);
        f.beaconAt(1, 0);
        f.beaconAt(0, BEACON_AIRTIME + DIFS); // idle exactly DIFS: no backoff
        f.runUntil(10 * MILLIS);
        assertThat(f.heardBy(1)).extracting(Reception::at)
                .containsExactly(2 * BEACON_AIRTIME + DIFS);
        assertThat(f.stats(0).deferred()).isZero();
    }

    @Test
    void aFrameSentLessThanDifsAfterAnotherEndsDefers() {
        ChannelFixture f = new ChannelFixture(DEFAULTS, 1);
        f.place(0, 0, 0);
        f.place(1, 100, 0);
        f.beaconAt(1, 0);
        f.beaconAt(0, BEACON_AIRTIME + DIFS - 1);
        f.runUntil(10 * MILLIS);
        assertThat(f.stats(0).deferred()).isEqualTo(1);
        assertThat(f.heardBy(1).get(0).at() - BEACON_AIRTIME)
                .isGreaterThanOrEqualTo(BEACON_AIRTIME + DIFS);
    }

    @Test
    void hiddenTerminalsCollideAtTheUavBetweenThemEvenWithCarrierSense() {
        ChannelFixture f = new ChannelFixture(DEFAULTS, 1);
        f.place(0, 0, 0);
        f.place(1, 700, 0);
        f.place(2, 1400, 0); // 1400 m from 0: neither senses the other
        f.beaconAt(0, 0);
        f.beaconAt(2, 100 * MICROS);
        f.runUntil(10 * MILLIS);
        assertThat(f.heardBy(1)).isEmpty();
        assertThat(f.stats(1).lostToCollision()).isEqualTo(2);
        assertThat(f.stats(2).deferred()).isZero();
        assertThat(f.stats(0).lostOutOfRange()).isEqualTo(1);
    }

    @Test
    void aFrameHeardOnlyAsInterferenceStillSpoilsALaterOne() {
        // 1 is sending when 0's frame starts, so it cannot receive it, but 0's energy is still
        // on the air at 1 when 2's frame starts there: 2's frame collides at 1.
        ChannelFixture f = new ChannelFixture(NO_SENSING, 1);
        f.place(0, 0, 0);
        f.place(1, 700, 0);
        f.place(2, 1400, 0);
        f.sendAt(1, 0, new byte[10]); // 100 µs on the air
        f.beaconAt(0, 50 * MICROS);
        f.beaconAt(2, 300 * MICROS);
        f.runUntil(10 * MILLIS);
        assertThat(f.stats(1).lostWhileSending()).isEqualTo(1);
        assertThat(f.stats(1).lostToCollision()).isEqualTo(1);
        assertThat(f.heardBy(1)).isEmpty();
    }

    @Test
    void aUavSendsOneFrameAtATimeInTheOrderGiven() {
        ChannelFixture f = new ChannelFixture(NO_SENSING, 1);
        f.place(0, 0, 0);
        f.place(1, 100, 0);
        for (int i = 0; i < 3; i++) {
            byte[] b = new byte[328];
            b[0] = (byte) i;
            f.sendAt(0, MILLIS, b);
        }
        f.runUntil(10 * MILLIS);
        assertThat(f.heardBy(1)).extracting(Reception::at).containsExactly(
                MILLIS + BEACON_AIRTIME, MILLIS + 2 * BEACON_AIRTIME, MILLIS + 3 * BEACON_AIRTIME);
        assertThat(f.heardBy(1)).extracting(r -> r.data()[0]).containsExactly((byte) 0,
                (byte) 1, (byte) 2);
        assertThat(f.stats(0).waitedForOwnFrame()).isEqualTo(2);
    }

    @Test
    void withCarrierSenseAUavBacksOffBetweenItsOwnFrames() {
        ChannelFixture f = new ChannelFixture(DEFAULTS, 1);
        f.place(0, 0, 0);
        f.place(1, 100, 0);
        f.beaconAt(0, MILLIS);
        f.beaconAt(0, MILLIS);
        f.runUntil(10 * MILLIS);
        List<Reception> at1 = f.heardBy(1);
        assertThat(at1).hasSize(2);
        long gap = at1.get(1).at() - BEACON_AIRTIME - at1.get(0).at();
        assertThat(gap).isBetween(DIFS, DIFS + 15 * SLOT);
        assertThat((gap - DIFS) % SLOT).isZero();
        assertThat(f.stats(0).waitedForOwnFrame()).isEqualTo(1);
    }

    @Test
    void twoUavsDeferringBehindTheSameFrameCollideAboutOnceInSixteen() {
        // Both draw 0..15 slots; only equal draws end in the same slot (CCA 4 µs < slot 9 µs).
        ChannelFixture f = new ChannelFixture(DEFAULTS, 42);
        f.place(0, 0, 0);
        f.place(1, 100, 0);
        f.place(2, 0, 100);
        f.place(3, 100, 100);
        int trials = 4000;
        for (int i = 0; i < trials; i++) {
            long t = i * 10 * MILLIS;
            f.beaconAt(0, t);
            f.beaconAt(1, t + 100 * MICROS);
            f.beaconAt(2, t + 100 * MICROS);
        }
        f.runUntil(trials * 10 * MILLIS);
        ChannelStats at3 = f.stats(3);
        long collided = at3.lostToCollision() / 2;
        // Binomial(4000, 1/16): mean 250, sd 15.3; allow 5 sd.
        assertThat(collided).as("trials where the two deferring UAVs collided")
                .isBetween(250L - 77, 250L + 77);
        assertThat(at3.received()).isEqualTo(3L * trials - 2 * collided);
        assertThat(f.stats(1).deferred() + f.stats(2).deferred()).isEqualTo(2L * trials);
    }

    @Test
    void aFullReceiveBufferDropsTheFrame() {
        ChannelFixture f = new ChannelFixture(DEFAULTS.withReceiveBufferBytes(100), 1);
        f.place(0, 0, 0);
        f.place(1, 100, 0);
        f.beaconAt(0, 0);
        f.sendAt(0, MILLIS, new byte[60]);
        f.runUntil(10 * MILLIS);
        assertThat(f.stats(1).lostBufferFull()).isEqualTo(1);
        assertThat(f.heardBy(1)).extracting(Reception::length).containsExactly(60);
    }

    @Test
    void theDefaultBufferNeverFillsBecauseTheIntegratorDrainsIt() {
        ChannelFixture f = new ChannelFixture(NO_SENSING.withCollisionDetection(false), 1);
        f.place(0, 0, 0);
        for (long id = 1; id <= 30; id++) {
            f.place(id, id, 0);
            f.sendAt(id, 0, new byte[1472]);
        }
        f.runUntil(10 * MILLIS);
        // 30 overlapping 1472-byte frames (44 kB) and a 160 kB buffer: nothing is dropped.
        assertThat(f.stats(0).received()).isEqualTo(30);
        assertThat(f.channel.stats().lostBufferFull()).isZero();
    }

    @Test
    void positionsAreReadAgainOnceTheRefreshPeriodHasPassed() {
        ChannelFixture f = new ChannelFixture(DEFAULTS, 1);
        AtomicReference<UtmPoint> where = new AtomicReference<>(new UtmPoint(700, 0, 50));
        f.place(0, 0, 0);
        f.place(1, where::get);
        f.beaconAt(0, 0);
        f.scheduler.at(10 * MILLIS, Phase.PHYSICS,
                now -> where.set(new UtmPoint(900, 0, 50)));
        f.beaconAt(0, 50 * MILLIS);  // the snapshot taken at 0 ms is still current
        f.beaconAt(0, 150 * MILLIS); // refreshed: 900 m is out of range
        f.runUntil(200 * MILLIS);
        assertThat(f.heardBy(1)).extracting(Reception::at)
                .containsExactly(BEACON_AIRTIME, 50 * MILLIS + BEACON_AIRTIME);
        assertThat(f.stats(1).lostOutOfRange()).isEqualTo(1);
    }

    @Test
    void refreshPositionsTakesEffectAtOnce() {
        ChannelFixture f = new ChannelFixture(DEFAULTS, 1);
        AtomicReference<UtmPoint> where = new AtomicReference<>(new UtmPoint(700, 0, 50));
        f.place(0, 0, 0);
        f.place(1, where::get);
        f.beaconAt(0, 0);
        f.scheduler.at(10 * MILLIS, Phase.PHYSICS, now -> {
            where.set(new UtmPoint(900, 0, 50));
            f.channel.refreshPositions();
        });
        f.beaconAt(0, 20 * MILLIS);
        f.runUntil(100 * MILLIS);
        assertThat(f.heardBy(1)).hasSize(1);
        assertThat(f.stats(1).lostOutOfRange()).isEqualTo(1);
    }

    @Test
    void aReceiverMayBroadcastFromItsCallback() {
        ChannelFixture f = new ChannelFixture(DEFAULTS, 1);
        f.place(0, 0, 0);
        byte[] reply = new byte[40];
        Endpoint[] one = new Endpoint[1];
        one[0] = f.channel.attach(1, () -> new UtmPoint(100, 0, 50),
                (from, data, length, now) -> one[0].broadcast(reply, 0, reply.length));
        f.beaconAt(0, 0);
        f.runUntil(10 * MILLIS);
        // The reply senses 0's frame, which has just ended, and defers by DIFS and a backoff.
        assertThat(f.heardBy(0)).hasSize(1);
        assertThat(f.heardBy(0).get(0).at()).isBetween(BEACON_AIRTIME + DIFS + 152 * MICROS,
                BEACON_AIRTIME + DIFS + 15 * SLOT + 152 * MICROS);
        assertThat(one[0].stats().deferred()).isEqualTo(1);
    }

    @Test
    void aReplyStartedInACallbackDoesNotSpoilAnotherFrameEndingAtThatInstant() {
        // 1 hears 0's frame and replies at once (no carrier sense); the reply starts the very
        // instant 0's frame ends, so at 2 the two frames touch but do not overlap.
        ChannelFixture f = new ChannelFixture(NO_SENSING, 1);
        f.place(0, 0, 0);
        byte[] reply = new byte[40];
        Endpoint[] one = new Endpoint[1];
        one[0] = f.channel.attach(1, () -> new UtmPoint(100, 0, 50),
                (from, data, length, now) -> one[0].broadcast(reply, 0, reply.length));
        f.place(2, 0, 100); // after 1 in the delivery order
        f.beaconAt(0, 0);
        f.runUntil(10 * MILLIS);
        assertThat(f.heardBy(2)).extracting(Reception::from, Reception::at).containsExactly(
                tuple(0L, BEACON_AIRTIME), tuple(1L, BEACON_AIRTIME + 152 * MICROS));
        assertThat(f.stats(2).lostToCollision()).isZero();
    }

    @Test
    void aReceiverThatStartsSendingInACallbackStillReceivesAFrameEndingThatInstant() {
        // Two frames end together at 2 (no collision detection); 2 replies to the first at
        // once, so it is on the air when the second is handed over: it still overlapped none.
        ChannelFixture f = new ChannelFixture(NO_SENSING.withCollisionDetection(false), 1);
        f.place(0, 0, 0);
        f.place(1, 100, 0);
        byte[] reply = new byte[40];
        Endpoint[] two = new Endpoint[1];
        two[0] = f.channel.attach(2, () -> new UtmPoint(0, 100, 50), (from, data, length, now) -> {
            if (from == 0) {
                two[0].broadcast(reply, 0, reply.length);
            }
        });
        f.beaconAt(0, 0);
        f.beaconAt(1, 0);
        f.runUntil(10 * MILLIS);
        assertThat(two[0].stats().received()).isEqualTo(2);
        assertThat(two[0].stats().lostWhileSending()).isZero();
    }

    @Test
    void misuseIsRejected() {
        ChannelFixture f = new ChannelFixture(DEFAULTS, 1);
        Endpoint a = f.place(0, 0, 0);
        assertThatThrownBy(() -> f.place(0, 5, 5)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("attached already");
        assertThatThrownBy(() -> a.broadcast(new byte[1473], 0, 1473))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("1472");
        assertThatThrownBy(() -> a.broadcast(new byte[10], 5, 6))
                .isInstanceOf(IndexOutOfBoundsException.class);
        assertThat(a.stats().sent()).isZero();
        assertThat(f.channel.endpoint(0)).containsSame(a);
        assertThat(f.channel.endpoint(9)).isEmpty();
    }

    @Test
    void framesHandedOverWholeReachTheSameReceiversAsOneByOne() {
        // A busy patch of 40 UAVs, some out of each other's range: carrier sense, collisions
        // and half duplex all bite, and the frame sink must see what the receivers saw.
        ChannelFixture one = new ChannelFixture(DEFAULTS, 3);
        ChannelFixture whole = new ChannelFixture(DEFAULTS, 3);
        List<List<Reception>> byIndex = new ArrayList<>();
        whole.channel.deliverFramesTo((from, data, length, now, receivers, count) -> {
            for (int k = 0; k < count; k++) {
                byIndex.get(receivers[k]).add(new Reception(from, now, data, length));
            }
        });
        SplittableRandom random = new SplittableRandom(9);
        for (long id = 0; id < 40; id++) {
            double x = random.nextDouble(1500);
            double y = random.nextDouble(1500);
            long first = random.nextLong(200 * MILLIS);
            for (ChannelFixture f : List.of(one, whole)) {
                f.place(id, x, y);
                f.beaconsEvery(id, first, 200 * MILLIS, 328);
            }
            byIndex.add(new ArrayList<>());
        }
        one.runUntil(3_000 * MILLIS);
        whole.runUntil(3_000 * MILLIS);
        long delivered = 0;
        for (int id = 0; id < 40; id++) {
            assertThat(whole.heardBy(id)).isEmpty();
            assertThat(byIndex.get(id)).extracting(Reception::from, Reception::at)
                    .isEqualTo(one.heardBy(id).stream()
                            .map(r -> tuple(r.from(), r.at())).toList());
            assertThat(whole.stats(id)).isEqualTo(one.stats(id));
            delivered += one.heardBy(id).size();
        }
        assertThat(delivered).isGreaterThan(1000);
        assertThat(one.channel.stats().lostToCollision()).isPositive();
    }
}
