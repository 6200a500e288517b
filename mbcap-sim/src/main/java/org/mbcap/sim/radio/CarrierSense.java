package org.mbcap.sim.radio;

import org.mbcap.sim.engine.EventScheduler;
import org.mbcap.sim.engine.Phase;

/**
 * Decides when a UAV may put its frame on the air: the 802.11 DCF for broadcasts
 * (IEEE 802.11-1999 §9.2; 802.11a timing from {@link ChannelConfig}). A frame that finds
 * the medium idle for at least DIFS goes at once; otherwise the UAV draws a backoff of 0..CW
 * slots, waits until the medium is idle, then DIFS, then counts the slots down, freezing the
 * count whenever a frame in audible range starts, and sends when it reaches 0. After its own
 * frame a UAV with more to send always backs off (post-backoff). Broadcasts get no
 * acknowledgement, so the window never doubles.
 *
 * <p>Differs from ArduSim (reference §7.4, "Send", steps 1-2): the reference polls the medium
 * every 1 ms and, through a µs/ms mix-up, waits far too long for its own previous frame; here
 * every wait is an event at the exact time. The reference also senses only UAVs its in-range
 * matrix marks; here a UAV senses every frame within the model's audible range, since carrier
 * sense detects energy, not decodable frames.
 *
 * <p>A frame becomes detectable {@link #CCA_NANOS} after it starts, so two UAVs whose backoffs
 * end in the same slot both send and collide, as in 802.11. The event-driven countdown freezes
 * at frame starts only; a frame that began less than CCA_NANOS before a UAV starts a backoff
 * is taken as already sensed, an approximation within 4 µs.
 */
final class CarrierSense {

    /**
     * Time for a receiver to detect that the medium is busy [ns]: aCCATime of the 802.11a OFDM
     * PHY, under 4 µs (IEEE 802.11a-1999 §17.4.4).
     */
    static final long CCA_NANOS = 4_000;

    private final EventScheduler scheduler;
    private final long difs;
    private final long slot;
    private final int window;

    CarrierSense(ChannelConfig config, EventScheduler scheduler) {
        this.scheduler = scheduler;
        this.difs = config.difsNanos();
        this.slot = config.slotNanos();
        this.window = config.contentionWindow();
    }

    /**
     * Returns whether {@code x} may send its head-of-line frame at {@code now}; if not, starts
     * its backoff and schedules {@link Endpoint#accessTask} for when the backoff ends.
     * {@code afterOwnFrame} marks the post-backoff at the end of x's own frame. x's neighbour
     * cache must be current; {@code hot} is the channel's per-UAV array of frame times.
     */
    boolean mayStartNow(Endpoint x, long now, boolean afterOwnFrame, long[] hot) {
        long sensedEnd = Endpoint.NEVER;
        long ownEnd = hot[x.index * Channel.STRIDE + Channel.TX_END];
        long latestEnd = ownEnd;
        int[] neighbours = x.neighbours;
        for (int k = 0; k < x.neighbourCount; k++) {
            int jb = neighbours[k] * Channel.STRIDE;
            long txEnd = hot[jb + Channel.TX_END];
            // A frame only just begun is not yet sensed: the one before it is the last heard.
            long heardEnd = hot[jb + Channel.TX_START] + CCA_NANOS <= now ? txEnd
                    : hot[jb + Channel.PREV_TX_END];
            sensedEnd = Math.max(sensedEnd, heardEnd);
            latestEnd = Math.max(latestEnd, txEnd);
        }
        boolean busy = sensedEnd > now - difs;
        if (busy) {
            x.deferred++;
        }
        if (!busy && !afterOwnFrame && ownEnd <= now - difs) {
            return true;
        }
        x.slotsLeft = x.backoffRandom.nextInt(window + 1);
        x.busyUntil = Math.max(latestEnd, now - difs);
        x.countdownStart = x.busyUntil + difs;
        x.access = Endpoint.Access.CONTENDING;
        schedule(x);
        return false;
    }

    /**
     * Freezes the backoff of {@code x}, if it is counting down, because a frame audible to it
     * occupies the air from {@code start} to {@code end}: the slots that passed before the
     * frame was detected are spent, the rest count down once the medium has been idle for DIFS
     * after the frame. A backoff that ends before the frame can be detected is left alone: x
     * sends too, and the two frames collide.
     */
    void frameStarted(Endpoint x, long start, long end) {
        if (x.access != Endpoint.Access.CONTENDING) {
            return;
        }
        long detected = start + CCA_NANOS;
        if (x.accessAt <= detected) {
            return;
        }
        if (detected > x.countdownStart) {
            x.slotsLeft -= (int) ((detected - x.countdownStart) / slot);
        }
        x.busyUntil = Math.max(x.busyUntil, end);
        x.countdownStart = x.busyUntil + difs;
        x.accessEvent.cancel();
        schedule(x);
    }

    private void schedule(Endpoint x) {
        x.accessAt = x.countdownStart + x.slotsLeft * slot;
        x.accessEvent = scheduler.at(x.accessAt, Phase.RADIO, x.accessTask);
    }
}
