package org.mbcap.sim.run;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.util.ArrayList;
import java.util.List;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import java.util.function.Supplier;
import org.mbcap.geo.UtmPoint;
import org.mbcap.net.DatagramSource;
import org.mbcap.net.Radio;
import org.mbcap.net.UdpBroadcastRadio;
import org.mbcap.runtime.Clock;
import org.mbcap.sim.engine.EventScheduler;
import org.mbcap.sim.engine.RandomStreams;
import org.mbcap.sim.radio.Channel;
import org.mbcap.sim.radio.ChannelConfig;
import org.mbcap.sim.radio.ChannelStats;
import org.mbcap.sim.radio.ReceiveQueue;

/**
 * The UAVs' radios of one real-time run ({@link RealTimeSimulation}, {@link
 * ViaMavlinkSimulation}): real UDP broadcast on loopback, one free port for the fleet, or the
 * simulated channel, which the UAVs' threads and the channel's own thread share under one
 * lock. That thread ({@link #drive}) keeps the channel's virtual clock in step with the run's
 * clock.
 */
final class RealTimeRadios {

    /** One UAV's radio: what its Beaconing sends through and what its Listener reads. */
    record Attached(Radio radio, DatagramSource source) {
    }

    private final boolean udp;
    private final Channel channel;
    private final EventScheduler channelClock = new EventScheduler(0);
    private final Object channelLock = new Object();
    private final InetAddress loopback;
    private final int port;
    private final List<AutoCloseable> opened = new ArrayList<>();
    private Thread driver;

    /**
     * Radios over UDP on {@code udpPort} (0: a free one) if {@code udp}, else over a simulated
     * channel as {@code spec} says, its randomness drawn from {@code streams}.
     */
    RealTimeRadios(boolean udp, int udpPort, ChannelConfig spec, RandomStreams streams)
            throws IOException {
        this.udp = udp;
        this.channel = new Channel(spec, channelClock, streams);
        this.loopback = InetAddress.getByName("127.255.255.255");
        this.port = udp ? (udpPort != 0 ? udpPort : freePort()) : 0;
    }

    /** Opens the radio of UAV {@code id}, which stands at {@code position} on the channel. */
    Attached attach(long id, Supplier<UtmPoint> position) throws IOException {
        if (udp) {
            UdpBroadcastRadio r = UdpBroadcastRadio.open(loopback, port);
            opened.add(r);
            return new Attached(r, r);
        }
        ReceiveQueue queue = new ReceiveQueue();
        opened.add(queue);
        var endpoint = channel.attach(id, position, queue);
        Radio radio = (d, o, l) -> {
            synchronized (channelLock) {
                endpoint.broadcast(d, o, l);
            }
        };
        return new Attached(radio, queue);
    }

    /**
     * Starts the channel's thread, if the radios are on the simulated channel and any was
     * opened: until {@code stop} says so, it runs the channel up to the time of {@code clock}
     * since {@code t0}, 1 ms of wall time at a time.
     */
    void drive(Clock clock, long t0, BooleanSupplier stop) {
        if (udp || opened.isEmpty()) {
            return;
        }
        driver = new Thread(() -> {
            while (!stop.getAsBoolean()) {
                synchronized (channelLock) {
                    channelClock.runUntil(Math.max(channelClock.now(), clock.nanoTime() - t0));
                }
                try {
                    Thread.sleep(1);
                } catch (InterruptedException e) {
                    return;
                }
            }
        }, "sim-channel");
        driver.setDaemon(true);
        driver.start();
    }

    /**
     * Closes every radio opened, telling {@code failure} of each that cannot be closed, and
     * waits up to 1 s for the channel's thread, whose stop must have been asked for.
     */
    void close(Consumer<Exception> failure) {
        for (AutoCloseable r : opened) {
            try {
                r.close();
            } catch (Exception e) {
                failure.accept(e);
            }
        }
        if (driver != null) {
            try {
                driver.join(1000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }

    /** Returns the run's channel counters, {@code seconds} into it. */
    ChannelStats stats(double seconds) {
        synchronized (channelLock) {
            if (!udp) {
                return channel.stats();
            }
            long sent = 0;
            long received = 0;
            for (AutoCloseable r : opened) {
                UdpBroadcastRadio u = (UdpBroadcastRadio) r;
                sent += u.sentCount();
                received += u.receivedCount();
            }
            // Every socket also hears its own broadcasts; those are not deliveries.
            return new ChannelStats(sent, 0, 0, 0, 0, 0, 0, Math.max(0, received - sent), 0,
                    Math.round(seconds * 1e9));
        }
    }

    /** Returns a UDP port free on this host now. */
    static int freePort() {
        try (DatagramSocket s = new DatagramSocket(0)) {
            return s.getLocalPort();
        } catch (IOException e) {
            throw new UncheckedIOException("no free UDP port", e);
        }
    }
}
