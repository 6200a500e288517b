package org.mbcap.sim.radio;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.mbcap.sim.radio.ChannelFixture.BEACON_AIRTIME;
import static org.mbcap.sim.radio.ChannelFixture.MILLIS;
import static org.mbcap.sim.radio.ChannelFixture.SECONDS;

import java.util.SplittableRandom;
import org.assertj.core.api.Assertions;
import org.junit.jupiter.api.Test;

/**
 * Reference Decision 6: the channel must not starve the protocol. The reference delivered 28 %
 * of beacons at 5 UAVs and 2 % at 100; here delivery falls only as the channel load predicts.
 */
class ChannelLoadTest {

    private static final long PERIOD = 200 * MILLIS;

    @Test
    void hundredUavsInRangeAt5HzDeliverAtLeast80PercentOfBeacons() {
        ChannelStats s = runFleet(100, 60);
        // 100 UAVs × 5 beacons/s × 536 µs: 26.8 % of the air.
        assertThat(s.airtimeUtilisation()).isCloseTo(100 * 5 * BEACON_AIRTIME / 1e9,
                within(0.002));
        assertThat(s.lostOutOfRange()).isZero();
        printed(() -> assertThat(s.deliveryRatio())
                .as("100 UAVs, 60 s, 5 Hz, 328 B: delivered %.2f %% of %d copies; lost %d to "
                        + "collision, %d while sending; %d of %d frames deferred; airtime "
                        + "%.1f %%", 100 * s.deliveryRatio(), s.offered(), s.lostToCollision(),
                        s.lostWhileSending(), s.deferred(), s.sent(),
                        100 * s.airtimeUtilisation())
                .isGreaterThanOrEqualTo(0.80));
    }

    @Test
    void fiveUavsInRangeAt5HzLoseAlmostNoBeacon() {
        ChannelStats s = runFleet(5, 60);
        printed(() -> assertThat(s.deliveryRatio())
                .as("5 UAVs, 60 s, 5 Hz, 328 B: delivered %.3f %% of %d copies (reference: 28 %%)",
                        100 * s.deliveryRatio(), s.offered())
                .isGreaterThanOrEqualTo(0.99));
    }

    /**
     * Runs {@code n} UAVs within 500 × 500 m (all in the 800 m range), each sending a 328-byte
     * beacon every 200 ms from a random phase, with carrier sense and collision detection.
     */
    private static ChannelStats runFleet(int n, int seconds) {
        ChannelFixture f = new ChannelFixture(ChannelConfig.defaults(), 2024);
        SplittableRandom layout = new SplittableRandom(n);
        for (long id = 0; id < n; id++) {
            f.place(id, layout.nextDouble(500), layout.nextDouble(500));
            f.beaconsEvery(id, layout.nextLong(PERIOD), PERIOD, 328);
        }
        f.runUntil(seconds * SECONDS);
        ChannelStats s = f.channel.stats();
        assertThat(s.sent()).isEqualTo((long) n * seconds * 5);
        return s;
    }

    /** Runs {@code check} with AssertJ printing its description, so the figure is in the log. */
    private static void printed(Runnable check) {
        Assertions.setPrintAssertionsDescription(true);
        try {
            check.run();
        } finally {
            Assertions.setPrintAssertionsDescription(false);
        }
    }
}
