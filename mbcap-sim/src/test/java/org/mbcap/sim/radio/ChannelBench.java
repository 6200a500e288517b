package org.mbcap.sim.radio;

import java.util.Locale;
import java.util.SplittableRandom;
import org.mbcap.geo.UtmPoint;
import org.mbcap.sim.engine.EventScheduler;
import org.mbcap.sim.engine.Phase;

/**
 * Measures deliveries per wall-clock second: 1000 UAVs flying straight at 5-15 m/s inside a
 * 5 × 5 km box (bouncing off its sides), 800 m fixed range, carrier sense and collision
 * detection on, each sending a 328-byte beacon every 200 ms from a random phase. A command,
 * not a test (style.md §6.8): run {@code main} with the test classpath.
 *
 * <p>Arguments (all optional): UAVs, box side [m], simulated seconds, rounds.
 */
public final class ChannelBench {

    private static final long MILLIS = 1_000_000;

    private ChannelBench() {
    }

    /** Runs the benchmark and prints one line per round. */
    public static void main(String[] args) {
        int n = args.length > 0 ? Integer.parseInt(args[0]) : 1000;
        double side = args.length > 1 ? Double.parseDouble(args[1]) : 5000;
        int seconds = args.length > 2 ? Integer.parseInt(args[2]) : 60;
        int rounds = args.length > 3 ? Integer.parseInt(args[3]) : 3;
        System.out.printf(Locale.ROOT, "%d UAVs, %.0f x %.0f m, 800 m range, 5 Hz x 328 B, "
                + "%d s simulated per round%n", n, side, side, seconds);
        for (int round = 1; round <= rounds; round++) {
            runRound(round, n, side, seconds);
        }
    }

    private static void runRound(int round, int n, double side, int seconds) {
        EventScheduler scheduler = new EventScheduler(0);
        Channel channel = new Channel(ChannelConfig.defaults(), scheduler, round);
        SplittableRandom random = new SplittableRandom(round);
        long[] transmissions = new long[1];
        long[] deliveries = new long[1];
        Object[] lastArray = new Object[1];
        // One shared counter: the integrator would decode once per distinct array.
        Receiver receiver = (from, data, length, now) -> {
            deliveries[0]++;
            if (data != lastArray[0]) {
                lastArray[0] = data;
                transmissions[0]++;
            }
        };
        for (long id = 0; id < n; id++) {
            double x0 = random.nextDouble(side);
            double y0 = random.nextDouble(side);
            double speed = random.nextDouble(5, 15);
            double heading = random.nextDouble(2 * Math.PI);
            double vx = speed * Math.cos(heading);
            double vy = speed * Math.sin(heading);
            Endpoint radio = channel.attach(id, () -> {
                double t = scheduler.now() / 1e9;
                return new UtmPoint(bounce(x0 + vx * t, side), bounce(y0 + vy * t, side), 50);
            }, receiver);
            byte[] beacon = new byte[328];
            scheduler.every(random.nextLong(200 * MILLIS), 200 * MILLIS, Phase.BEACONING,
                    now -> radio.broadcast(beacon, 0, beacon.length));
        }
        long wallStart = System.nanoTime();
        scheduler.runUntil(seconds * 1_000_000_000L);
        double wall = (System.nanoTime() - wallStart) / 1e9;
        ChannelStats s = channel.stats();
        System.out.printf(Locale.ROOT, "round %d: %.2f s wall, %.0f deliveries/s, "
                + "%.0f frames/s, speed-up %.0fx; delivered %.1f %% of copies in range "
                + "(%d received, %d collisions, %d while sending), %.1f copies per frame, "
                + "%d of %d frames deferred, airtime %.0f %% of %d s (spatial reuse)%n",
                round, wall, deliveries[0] / wall, transmissions[0] / wall, seconds / wall,
                100 * s.inRangeDeliveryRatio(), s.received(), s.lostToCollision(),
                s.lostWhileSending(), (double) deliveries[0] / transmissions[0], s.deferred(),
                s.sent(), 100 * s.airtimeUtilisation(), seconds);
    }

    /** Folds a free coordinate back into [0, side], as if the UAV bounced off the walls. */
    private static double bounce(double v, double side) {
        double m = Math.floorMod((long) Math.floor(v / side), 2L) == 0
                ? v - side * Math.floor(v / side)
                : side - (v - side * Math.floor(v / side));
        return Math.min(side, Math.max(0, m));
    }
}
