package org.mbcap.sim.radio;

/**
 * Takes every delivery of one frame at once, at the end of its airtime (see {@link
 * Channel#deliverFramesTo}): the receivers are channel indices, in the order the per-receiver
 * {@link Receiver}s would have been called.
 */
@FunctionalInterface
public interface FrameReceivers {

    /**
     * Receives the frame of {@code length} bytes from {@code fromId}, ended at {@code now},
     * at the UAVs of the first {@code count} indices in {@code receivers}. The channel reuses
     * {@code receivers} for its next frame; {@code data} is the frame's own array, as in
     * {@link Receiver#receive}.
     */
    void received(long fromId, byte[] data, int length, long now, int[] receivers, int count);
}
