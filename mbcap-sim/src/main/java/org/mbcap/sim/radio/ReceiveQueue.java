package org.mbcap.sim.radio;

import java.io.IOException;
import java.util.Arrays;
import java.util.concurrent.LinkedBlockingQueue;
import org.mbcap.net.DatagramSource;

/**
 * Hands the channel's deliveries to a Listener thread in real-time runs: the channel thread
 * puts each datagram in, the UAV's listener thread blocks on {@link #receive} as it would on a
 * socket. Unbounded as the reference's buffer is drained instantly; {@link #close()} ends the
 * waiting thread as closing a socket does.
 */
public final class ReceiveQueue implements Receiver, DatagramSource, AutoCloseable {

    private static final byte[] CLOSED = new byte[0];

    private final LinkedBlockingQueue<byte[]> queue = new LinkedBlockingQueue<>();
    private volatile boolean closed;

    @Override
    public void receive(long fromId, byte[] data, int length, long now) {
        if (!closed) {
            queue.add(length == data.length ? data : Arrays.copyOf(data, length));
        }
    }

    @Override
    public int receive(byte[] buffer) throws IOException {
        byte[] d;
        try {
            d = queue.take();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IOException("interrupted", e);
        }
        if (d == CLOSED) {
            queue.add(CLOSED);  // wake any other waiter too
            throw new IOException("closed");
        }
        int n = Math.min(d.length, buffer.length);
        System.arraycopy(d, 0, buffer, 0, n);
        return d.length;
    }

    @Override
    public void close() {
        closed = true;
        queue.add(CLOSED);
    }
}
