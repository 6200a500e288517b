package org.mbcap.net;

import java.io.IOException;

/**
 * Sends beacons to every UAV in range: a real UDP broadcast, or the simulator's channel
 * model. The bytes are copied or sent before the call returns, so the caller may reuse them.
 */
@FunctionalInterface
public interface Radio {

    /** Broadcasts {@code length} bytes of {@code data} from {@code offset}. */
    void broadcast(byte[] data, int offset, int length) throws IOException;
}
