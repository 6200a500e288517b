package org.mbcap.sim.radio;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.sim.radio.ChannelFixture.MILLIS;
import static org.mbcap.sim.radio.ChannelFixture.SECONDS;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.mbcap.sim.radio.ChannelFixture.Reception;

/** A run is a function of its seed (style.md §6.6): same seed, same bits. */
class ChannelDeterminismTest {

    /** What one run produced: per-UAV counters, then every delivery in order. */
    private record Outcome(List<ChannelStats> perUav, ChannelStats all, List<Reception> heard) {
    }

    @Test
    void theSameSeedGivesIdenticalStatsAndAnotherSeedDiffers() {
        Outcome first = run(11);
        Outcome again = run(11);
        Outcome other = run(12);
        assertThat(again.perUav()).isEqualTo(first.perUav());
        assertThat(again.all()).isEqualTo(first.all());
        assertThat(keys(again.heard())).isEqualTo(keys(first.heard()));
        assertThat(first.all().received()).isPositive();
        assertThat(other.all()).isNotEqualTo(first.all());
        assertThat(other.all().sent()).isEqualTo(first.all().sent());
    }

    /** 30 UAVs in 2 × 2 km at 5 Hz on the 5 GHz model; the layout is fixed, the seed varies. */
    private static Outcome run(long seed) {
        ChannelFixture f = new ChannelFixture(
                ChannelConfig.defaults().withRangeModel(RangeModel.WIFI_5GHZ), seed);
        SplittableRandom layout = new SplittableRandom(99);
        int n = 30;
        for (long id = 0; id < n; id++) {
            f.place(id, layout.nextDouble(2000), layout.nextDouble(2000));
            f.beaconsEvery(id, layout.nextLong(200 * MILLIS), 200 * MILLIS, 328);
        }
        f.runUntil(20 * SECONDS);
        List<ChannelStats> perUav = new ArrayList<>();
        List<Reception> heard = new ArrayList<>();
        for (long id = 0; id < n; id++) {
            perUav.add(f.stats(id));
            heard.addAll(f.heardBy(id));
        }
        return new Outcome(perUav, f.channel.stats(), heard);
    }

    private static List<String> keys(List<Reception> heard) {
        List<String> keys = new ArrayList<>();
        for (Reception r : heard) {
            keys.add(r.from() + "@" + r.at() + "#" + r.data()[0]);
        }
        return keys;
    }
}
