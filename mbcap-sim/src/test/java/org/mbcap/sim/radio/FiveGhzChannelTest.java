package org.mbcap.sim.radio;

import static org.assertj.core.api.Assertions.assertThat;
import static org.mbcap.sim.radio.ChannelFixture.BEACON_AIRTIME;
import static org.mbcap.sim.radio.ChannelFixture.MILLIS;
import static org.mbcap.sim.radio.ChannelFixture.SECONDS;

import java.util.Map;
import java.util.TreeMap;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;
import org.mbcap.sim.radio.ChannelFixture.Reception;

/** The 802.11a 5 GHz fit of reference §7.4, drawn per packet or per pair and second. */
class FiveGhzChannelTest {

    private static final ChannelConfig WIFI =
            ChannelConfig.defaults().withRangeModel(RangeModel.WIFI_5GHZ);

    @Test
    void lossRisesWithDistanceAsThePacketErrorRateOfTheFit() {
        ChannelFixture f = new ChannelFixture(WIFI, 7);
        f.place(0, 0, 0);
        f.place(1, 100, 0);
        f.place(2, 0, 500);
        f.place(3, -1000, 0);
        f.place(4, 0, -1300);
        f.place(5, 1400, 0); // beyond the ~1338 m where PER reaches 1
        int frames = 20_000;
        f.beaconsEvery(0, 0, 5 * MILLIS, 328);
        f.runUntil((frames - 1) * 5 * MILLIS + MILLIS);
        double[] distance = {100, 500, 1000, 1300};
        double previous = -1;
        for (int i = 0; i < distance.length; i++) {
            ChannelStats s = f.stats(i + 1);
            assertThat(s.offered()).isEqualTo(frames);
            double lost = 1.0 - (double) s.received() / frames;
            double per = Wifi5GhzFit.packetErrorRate(distance[i]);
            double sd = Math.sqrt(per * (1 - per) / frames);
            assertThat(lost).as("loss at %.0f m, PER %.4f", distance[i], per)
                    .isBetween(per - 5 * sd, per + 5 * sd);
            assertThat(lost).isGreaterThan(previous);
            previous = lost;
            assertThat(s.lostOutOfRange()).isEqualTo(frames - s.received());
        }
        assertThat(f.stats(5).received()).isZero();
        assertThat(f.stats(5).lostOutOfRange()).isEqualTo(frames);
    }

    @Test
    void perPairPerSecondLossesComeInWholeSecondsAndAreSymmetricAsTheReferences() {
        ChannelFixture f = new ChannelFixture(WIFI.withPerPairPerSecond(true), 7);
        f.place(0, 0, 0);
        f.place(1, 1000, 0);
        int seconds = 400;
        f.beaconsEvery(0, 0, 10 * MILLIS, 328);
        f.beaconsEvery(1, 5 * MILLIS, 10 * MILLIS, 328);
        f.runUntil(seconds * SECONDS);
        Map<Long, Integer> fromZero = perSecond(f, 1);
        Map<Long, Integer> fromOne = perSecond(f, 0);
        // A second is all or nothing: 100 frames of each UAV start in it.
        assertThat(fromZero.values()).containsOnly(100);
        assertThat(fromOne.values()).containsOnly(100);
        // The pair shares one draw per second, whichever way the frame goes.
        assertThat(new TreeSet<>(fromZero.keySet())).isEqualTo(new TreeSet<>(fromOne.keySet()));
        double good = (double) fromZero.size() / seconds;
        double pass = 1 - Wifi5GhzFit.packetErrorRate(1000);
        double sd = Math.sqrt(pass * (1 - pass) / seconds);
        assertThat(good).as("seconds in range at 1000 m").isBetween(pass - 5 * sd,
                pass + 5 * sd);
    }

    @Test
    void aFrameLostToThePerDrawStillCollidesWithAnother() {
        // 2 at 1300 m decodes little of 0, but 0's energy still spoils 1's frame at 2.
        ChannelFixture f = new ChannelFixture(WIFI.withCarrierSense(false), 7);
        f.place(0, 0, 0);
        f.place(1, 2600, 0);
        f.place(2, 1300, 0);
        int trials = 200;
        for (int i = 0; i < trials; i++) {
            f.beaconAt(0, i * 10 * MILLIS);
            f.beaconAt(1, i * 10 * MILLIS + 100_000);
        }
        f.runUntil(trials * 10 * MILLIS);
        ChannelStats at2 = f.stats(2);
        assertThat(at2.received()).isZero();
        assertThat(at2.lostOutOfRange() + at2.lostToCollision()).isEqualTo(2L * trials);
        assertThat(at2.lostToCollision()).isPositive();
    }

    private static Map<Long, Integer> perSecond(ChannelFixture f, long receiver) {
        Map<Long, Integer> count = new TreeMap<>();
        for (Reception r : f.heardBy(receiver)) {
            count.merge(Math.floorDiv(r.at() - BEACON_AIRTIME, SECONDS), 1, Integer::sum);
        }
        return count;
    }
}
