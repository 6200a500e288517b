package org.mbcap.sim.engine;

import java.nio.charset.StandardCharsets;
import java.util.SplittableRandom;
import java.util.random.RandomGenerator;

/**
 * Derives independent random streams from one run seed (style.md §6.6): each consumer (wind,
 * missions, GPS error of UAV 7, the channel's loss draws, ...) gets its own generator seeded
 * from (seed, stream name, id), so adding a consumer shifts no other and the same seed gives
 * the same run. Generators are {@link SplittableRandom}, whose algorithm is fixed by the JDK
 * specification, so streams are the same on every JVM.
 */
public final class RandomStreams {

    private final long seed;

    /** Creates the streams of run seed {@code seed}. */
    public RandomStreams(long seed) {
        this.seed = seed;
    }

    /** Returns the run seed. */
    public long seed() {
        return seed;
    }

    /** Returns a new generator for stream {@code name} of entity {@code id}. */
    public RandomGenerator stream(String name, long id) {
        long h = mix(seed ^ 0x9E3779B97F4A7C15L);
        for (byte b : name.getBytes(StandardCharsets.UTF_8)) {
            h = mix(h ^ b);
        }
        h = mix(h ^ id);
        return new SplittableRandom(h);
    }

    /** Returns a double in [0, 1) from the top 53 bits of {@code bits}. */
    public static double unit(long bits) {
        return (bits >>> 11) * 0x1.0p-53;
    }

    /** Returns a new generator for run-wide stream {@code name}. */
    public RandomGenerator stream(String name) {
        return stream(name, 0);
    }

    /**
     * Returns SplitMix64's finaliser of {@code z} (Steele, Lea and Flood, OOPSLA 2014): a
     * bijective scramble of 64 bits, for hash-based draws that must not allocate.
     */
    public static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }
}
