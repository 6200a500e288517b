package org.mbcap.sim.radio;

import java.util.SplittableRandom;
import java.util.random.RandomGenerator;

/**
 * Gives every consumer of randomness its own stream, named and keyed by UAV (style.md §6.6),
 * so adding a consumer shifts no other. The channel asks for {@code "radio-backoff"} and
 * {@code "radio-loss"} per UAV, and {@code "radio-link"} (UAV 0) for the per-pair draws.
 */
@FunctionalInterface
public interface RandomStreams {

    /** Returns a new generator for consumer {@code name} of UAV {@code uavId}. */
    RandomGenerator stream(String name, long uavId);

    /**
     * Returns streams derived from the run seed: the same (seed, name, UAV) always gives the
     * same sequence. {@code String.hashCode} is specified, so names hash alike everywhere.
     */
    static RandomStreams seeded(long seed) {
        return (name, uavId) -> new SplittableRandom(
                SeedMix.mix(SeedMix.mix(seed ^ SeedMix.mix(name.hashCode())) ^ uavId));
    }
}
