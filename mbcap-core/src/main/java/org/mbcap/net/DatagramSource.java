package org.mbcap.net;

import java.io.IOException;

/** Where a Listener thread blocks for the next datagram (a socket, or a simulated queue). */
@FunctionalInterface
public interface DatagramSource {

    /**
     * Blocks until a datagram arrives, copies it into {@code buffer} (truncating what does not
     * fit) and returns its length.
     *
     * @throws IOException when the source is closed or fails
     */
    int receive(byte[] buffer) throws IOException;
}
