package org.mbcap.sim.run;

/**
 * Chooses, simulated second by simulated second, whether a two-thread run hands its nodes'
 * work to the second thread or runs it on the scheduler's (docs/performance.md, "Two
 * threads"). The second thread pays only while it has a core to itself: beside another busy
 * process on a two-core machine, or while the host takes one of the cores, the hand-overs
 * wait and one thread flies faster (1000 UAVs next to a busy loop: 21.6x and 23.7x on two
 * threads, 24.6x and 25.2x on one). So it measures: after a stay in one mode it tries the
 * other for a few seconds and keeps whichever flew its seconds faster than the seconds just
 * before. The run is the same to the bit either way; only its wall time depends on this.
 *
 * <p>A stay that a trial confirms doubles, up to {@link #MAX_STAY} seconds, so a steady host
 * pays for few trials; a switch starts again from {@link #FIRST_STAY}.
 */
final class ThreadChoice {

    /** Simulated seconds in a mode before the first trial of the other. */
    static final int FIRST_STAY = 30;
    /** The longest stay between trials [s]. */
    static final int MAX_STAY = 240;
    /** Seconds compared on each side of a switch; the trial's first second is not counted. */
    static final int COMPARED = 4;
    /** The trial's mode must take less than this share of the wall time to be kept. */
    static final double MARGIN = 0.92;

    private boolean two;
    private int stay = FIRST_STAY;
    private int inMode;
    /** Seconds into the trial, or -1 between trials. */
    private int trial = -1;
    private final long[] recent = new long[COMPARED];
    private long before;
    private long during;
    private long seconds;
    private long secondsOnTwo;

    /** Starts on two threads if {@code two}, else on one, and stays there for good. */
    ThreadChoice(boolean two) {
        this.two = two;
        if (!two) {
            stay = Integer.MAX_VALUE;
        }
    }

    /** Tells whether the next simulated second flies on two threads. */
    boolean twoThreads() {
        return two;
    }

    /** Returns the share of the simulated seconds so far flown on two threads, 0 to 1. */
    double shareOnTwo() {
        return seconds == 0 ? (two ? 1 : 0) : (double) secondsOnTwo / seconds;
    }

    /**
     * Records that the simulated second just flown took {@code wallNanos} of wall time, in
     * the mode {@link #twoThreads()} gave for it; returns the mode for the next one.
     */
    boolean second(long wallNanos) {
        seconds++;
        if (two) {
            secondsOnTwo++;
        }
        if (trial < 0) {
            recent[inMode % COMPARED] = wallNanos;
            inMode++;
            if (inMode >= stay && inMode >= COMPARED) {
                before = 0;
                for (long w : recent) {
                    before += w;
                }
                during = 0;
                trial = 0;
                two = !two;
            }
            return two;
        }
        trial++;
        if (trial == 1) {
            // The switch's own second: the other thread's caches and the JIT settle.
            return two;
        }
        during += wallNanos;
        if (trial <= COMPARED) {
            return two;
        }
        if (during < before * MARGIN) {
            stay = FIRST_STAY;
        } else {
            two = !two;
            stay = Math.min(2 * stay, MAX_STAY);
        }
        trial = -1;
        inMode = 0;
        return two;
    }
}
