package org.mbcap.sim.radio;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;
import org.mbcap.geo.UtmPoint;
import org.mbcap.sim.engine.EventScheduler;
import org.mbcap.sim.engine.Phase;

/** A channel on a fresh scheduler, with UAVs placed by hand and every delivery recorded. */
final class ChannelFixture {

    /** One delivery as a receiver saw it. */
    record Reception(long from, long at, byte[] data, int length) {
    }

    static final long MICROS = 1_000;
    static final long MILLIS = 1_000_000;
    static final long SECONDS = 1_000_000_000;
    /** Airtime of a 328-byte beacon. */
    static final long BEACON_AIRTIME = 536 * MICROS;

    final EventScheduler scheduler = new EventScheduler(0);
    final Channel channel;
    private final Map<Long, Endpoint> radios = new HashMap<>();
    private final Map<Long, List<Reception>> heard = new HashMap<>();

    ChannelFixture(ChannelConfig config, long seed) {
        channel = new Channel(config, scheduler, seed);
    }

    /** Attaches UAV {@code id} standing at ({@code x}, {@code y}). */
    Endpoint place(long id, double x, double y) {
        UtmPoint p = new UtmPoint(x, y, 50);
        return place(id, () -> p);
    }

    /** Attaches UAV {@code id} whose position {@code position} supplies. */
    Endpoint place(long id, Supplier<UtmPoint> position) {
        List<Reception> log = new ArrayList<>();
        heard.put(id, log);
        Endpoint e = channel.attach(id, position,
                (from, data, length, now) -> log.add(new Reception(from, now, data, length)));
        radios.put(id, e);
        return e;
    }

    Endpoint radio(long id) {
        return radios.get(id);
    }

    /** Makes UAV {@code id} broadcast {@code payload} at {@code at}, as a Beaconing task. */
    void sendAt(long id, long at, byte[] payload) {
        scheduler.at(at, Phase.BEACONING, now -> radios.get(id).broadcast(payload, 0,
                payload.length));
    }

    /** Makes UAV {@code id} broadcast a 328-byte beacon, its id in byte 0, at {@code at}. */
    void beaconAt(long id, long at) {
        byte[] b = new byte[328];
        b[0] = (byte) id;
        sendAt(id, at, b);
    }

    /**
     * Makes UAV {@code id} broadcast a {@code bytes}-byte beacon every {@code period} from
     * {@code first}, reusing one buffer as the Beaconing task does.
     */
    void beaconsEvery(long id, long first, long period, int bytes) {
        byte[] buffer = new byte[bytes];
        Endpoint radio = radios.get(id);
        scheduler.every(first, period, Phase.BEACONING, now -> {
            buffer[0]++;
            radio.broadcast(buffer, 0, bytes);
        });
    }

    List<Reception> heardBy(long id) {
        return heard.get(id);
    }

    ChannelStats stats(long id) {
        return radios.get(id).stats();
    }

    void runUntil(long time) {
        scheduler.runUntil(time);
    }
}
