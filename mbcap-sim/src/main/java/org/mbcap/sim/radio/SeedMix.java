package org.mbcap.sim.radio;

/** Scrambles 64-bit keys into seeds and uniform numbers, without allocating. */
final class SeedMix {

    private SeedMix() {
    }

    /** Returns the SplitMix64 finaliser of {@code z} (Steele, Lea and Flood, OOPSLA 2014). */
    static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xbf58476d1ce4e5b9L;
        z = (z ^ (z >>> 27)) * 0x94d049bb133111ebL;
        return z ^ (z >>> 31);
    }

    /** Returns a double in [0, 1) from the top 53 bits of {@code bits}. */
    static double unit(long bits) {
        return (bits >>> 11) * 0x1.0p-53;
    }
}
