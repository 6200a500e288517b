package org.mbcap.sim.radio;

/**
 * Takes the datagrams the channel delivers to one UAV, at the end of each frame's airtime,
 * on the scheduler's thread, in {@link org.mbcap.sim.engine.Phase#RADIO}.
 */
@FunctionalInterface
public interface Receiver {

    /**
     * Receives {@code length} bytes, from index 0 of {@code data}, sent by UAV {@code fromId};
     * {@code now} is the frame's end time [ns].
     *
     * <p>Every receiver of one transmission gets the <em>same</em> array, so a decoder may
     * recognise it and decode once per transmission. Receivers must not modify it. The
     * channel never reuses it, so a receiver may keep it.
     */
    void receive(long fromId, byte[] data, int length, long now);
}
