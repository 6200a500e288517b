package org.mbcap.sim.radio;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.sim.radio.ChannelFixture.MILLIS;
import static org.mbcap.sim.radio.ChannelFixture.SECONDS;

import java.nio.ByteBuffer;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.mbcap.sim.radio.ChannelFixture.Reception;

/** Invariants of any run: every copy counted once, bytes intact, no overlap at a receiver. */
class ChannelAccountingProperties {

    @Property(tries = 80)
    void everyCopyIsCountedOnceAndDeliveredIntact(
            @ForAll RangeModel model,
            @ForAll boolean carrierSense,
            @ForAll boolean collisionDetection,
            @ForAll boolean perPairPerSecond,
            @ForAll @IntRange(min = 2, max = 25) int n,
            @ForAll long seed) {
        ChannelConfig config = ChannelConfig.defaults().withRangeModel(model)
                .withCarrierSense(carrierSense).withCollisionDetection(collisionDetection)
                .withPerPairPerSecond(perPairPerSecond);
        ChannelFixture f = new ChannelFixture(config, seed);
        SplittableRandom random = new SplittableRandom(seed);
        Map<String, byte[]> sentBytes = new HashMap<>();
        long[] sent = new long[n];
        for (int id = 0; id < n; id++) {
            f.place(id, random.nextDouble(3000), random.nextDouble(3000));
            int frames = random.nextInt(1, 20);
            for (int k = 0; k < frames; k++) {
                byte[] payload = new byte[random.nextInt(8, 1473)];
                random.nextBytes(payload);
                ByteBuffer.wrap(payload).putShort((short) id).putShort((short) k);
                sentBytes.put(id + "/" + k, payload.clone());
                f.sendAt(id, random.nextLong(2 * SECONDS), payload);
            }
            sent[id] = frames;
        }
        f.runUntil(10 * SECONDS); // 25 × 19 frames of ≤ 2.1 ms all end long before
        long total = Arrays.stream(sent).sum();
        ChannelStats all = f.channel.stats();
        assertThat(all.sent()).isEqualTo(total);
        assertThat(all.offered()).isEqualTo(total * (n - 1));
        for (int id = 0; id < n; id++) {
            ChannelStats s = f.stats(id);
            List<Reception> heard = f.heardBy(id);
            assertThat(s.offered()).isEqualTo(total - sent[id]);
            assertThat(s.received()).isEqualTo(heard.size());
            assertThat(s.lostBufferFull()).isZero();
            if (!carrierSense) {
                assertThat(s.deferred()).isZero();
            }
            for (Reception r : heard) {
                assertThat(r.from()).isNotEqualTo(id);
                ByteBuffer b = ByteBuffer.wrap(r.data());
                assertThat(b.getShort()).isEqualTo((short) r.from());
                assertThat(r.data()).isEqualTo(sentBytes.get(r.from() + "/" + b.getShort()));
            }
            if (collisionDetection) {
                assertNoTwoOverlap(heard);
            }
        }
    }

    /** With collision detection, frames received at one UAV never overlapped in time there. */
    private static void assertNoTwoOverlap(List<Reception> heard) {
        List<long[]> spans = new ArrayList<>();
        for (Reception r : heard) {
            spans.add(new long[] {r.at() - Airtime.nanos(r.length()), r.at()});
        }
        spans.sort((a, b) -> Long.compare(a[0], b[0]));
        for (int i = 1; i < spans.size(); i++) {
            assertThat(spans.get(i)[0]).isGreaterThanOrEqualTo(spans.get(i - 1)[1]);
        }
    }

    @Property(tries = 20)
    void aLateAttachedUavIsOfferedOnlyFramesThatEndAfterItJoins(
            @ForAll @IntRange(min = 1, max = 10) int early) {
        ChannelFixture f = new ChannelFixture(ChannelConfig.defaults(), 3);
        f.place(0, 0, 0);
        f.place(1, 10, 0);
        for (int k = 0; k < early; k++) {
            f.beaconAt(0, k * MILLIS * 10);
        }
        f.runUntil(early * MILLIS * 10);
        f.place(2, 0, 10);
        f.beaconAt(0, early * MILLIS * 10 + MILLIS);
        f.runUntil(SECONDS);
        assertThat(f.stats(2).offered()).isEqualTo(1);
        assertThat(f.stats(2).received()).isEqualTo(1);
        assertThat(f.stats(1).received()).isEqualTo(early + 1);
    }
}
