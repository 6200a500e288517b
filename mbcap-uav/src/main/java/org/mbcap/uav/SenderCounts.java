package org.mbcap.uav;

import java.io.IOException;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.LongAdder;
import org.mbcap.net.DatagramSource;

/**
 * Counts the datagrams the Listener gets by the sender id in their header (its first 8 bytes,
 * little-endian: paper Fig. 3), leaving out the UAV's own broadcasts, which it hears back. It
 * shows in the logs whom a deployed UAV heard and how often (the {@code beacons_from} records),
 * so a flight log tells a silent neighbour from a broken network. The id is read as claimed:
 * whether the beacon was valid (or, with a fleet key, authentic) is the Listener's count.
 */
final class SenderCounts implements DatagramSource {

    private static final int ID_BYTES = 8;

    private final DatagramSource source;
    private final long ownId;
    private final Map<Long, LongAdder> counts = new ConcurrentHashMap<>();

    /** Counts what {@code source} delivers to UAV {@code ownId}. */
    SenderCounts(DatagramSource source, long ownId) {
        this.source = source;
        this.ownId = ownId;
    }

    @Override
    public int receive(byte[] buffer) throws IOException {
        int length = source.receive(buffer);
        if (length >= ID_BYTES && buffer.length >= ID_BYTES) {
            long id = 0;
            for (int i = ID_BYTES - 1; i >= 0; i--) {
                id = (id << 8) | (buffer[i] & 0xFF);
            }
            if (id != ownId) {
                counts.computeIfAbsent(id, k -> new LongAdder()).increment();
            }
        }
        return length;
    }

    /** Returns the datagrams received so far from each other sender, by id. */
    Map<Long, Long> snapshot() {
        Map<Long, Long> out = new TreeMap<>();
        counts.forEach((id, n) -> out.put(id, n.sum()));
        return out;
    }
}
