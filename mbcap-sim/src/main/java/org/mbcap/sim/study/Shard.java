package org.mbcap.sim.study;

/**
 * Which runs of a study one process flies: those whose index (from 0, in the study's order) is
 * {@code index} modulo {@code count}. Slurm's array task K of N is shard K/N.
 *
 * @param index K, from 0 to count - 1
 * @param count N, at least 1
 */
public record Shard(int index, int count) {

    /** Every run: the unsharded study. */
    public static final Shard ALL = new Shard(0, 1);

    /** Checks 0 <= index < count. */
    public Shard {
        if (count < 1 || index < 0 || index >= count) {
            throw new IllegalArgumentException("a shard is K/N with N >= 1 and 0 <= K < N, was "
                    + index + "/" + count);
        }
    }

    /**
     * Parses {@code K/N}.
     *
     * @throws IllegalArgumentException saying what is wrong
     */
    public static Shard parse(String text) {
        String[] parts = text.trim().split("/", -1);
        if (parts.length != 2) {
            throw new IllegalArgumentException("a shard is K/N (e.g. 0/4), was '" + text + "'");
        }
        int k;
        int n;
        try {
            k = Integer.parseInt(parts[0].trim());
            n = Integer.parseInt(parts[1].trim());
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("a shard is K/N of whole numbers (e.g. 0/4), was '"
                    + text + "'");
        }
        if (n < 1 || k < 0 || k >= n) {
            throw new IllegalArgumentException("a shard K/N needs N >= 1 and 0 <= K < N, was '"
                    + text + "' (Slurm: --array=0-" + Math.max(0, n - 1) + ")");
        }
        return new Shard(k, n);
    }

    /** Tells whether run {@code runIndex} belongs to this shard. */
    public boolean owns(int runIndex) {
        return runIndex % count == index;
    }

    @Override
    public String toString() {
        return index + "/" + count;
    }
}
