package org.mbcap.uav.mavlink.gcs;

import java.io.IOException;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.SocketException;
import java.util.List;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;
import org.mbcap.uav.mavlink.Frames;
import org.mbcap.uav.mavlink.InboundMessage;

/**
 * One UDP socket to the ground stations: every frame goes to each endpoint as a datagram of
 * its own (as MAVProxy's {@code --out} sends them), and what a ground station sends back
 * (only from an endpoint's address) is decoded and handed to a handler on the port's reader
 * thread. A send that fails is counted, never thrown: a ground station that goes away must not
 * disturb the flight. Thread-safe.
 */
public final class GcsPort implements AutoCloseable {

    private static final System.Logger LOG = System.getLogger(GcsPort.class.getName());

    private final DatagramSocket socket;
    private final List<GcsEndpoint> endpoints;
    private final Consumer<InboundMessage> fromGcs;
    private final AtomicLong sent = new AtomicLong();
    private final AtomicLong failed = new AtomicLong();
    private final AtomicLong received = new AtomicLong();
    private final Thread reader;
    private volatile boolean closed;

    private GcsPort(DatagramSocket socket, List<GcsEndpoint> endpoints,
            Consumer<InboundMessage> fromGcs) {
        this.socket = socket;
        this.endpoints = List.copyOf(endpoints);
        this.fromGcs = fromGcs;
        this.reader = new Thread(this::readLoop, "gcs-reader");
        reader.setDaemon(true);
    }

    /** Opens a socket on a free local port for {@code endpoints}; {@code fromGcs} hears them. */
    public static GcsPort open(List<GcsEndpoint> endpoints, Consumer<InboundMessage> fromGcs)
            throws IOException {
        DatagramSocket s = new DatagramSocket(new InetSocketAddress(0));
        GcsPort p = new GcsPort(s, endpoints, fromGcs);
        p.reader.start();
        return p;
    }

    /** Returns the endpoints. */
    public List<GcsEndpoint> endpoints() {
        return endpoints;
    }

    /** Returns the local UDP port the frames leave from. */
    public int localPort() {
        return socket.getLocalPort();
    }

    /** Sends one frame, {@code len} bytes of {@code frame} from {@code off}, to every endpoint. */
    public void send(byte[] frame, int off, int len) {
        if (closed) {
            return;
        }
        for (GcsEndpoint e : endpoints) {
            try {
                socket.send(new DatagramPacket(frame, off, len, e.address()));
                sent.incrementAndGet();
            } catch (IOException | RuntimeException ex) {
                failed.incrementAndGet();  // no ground station there (yet): not our problem
            }
        }
    }

    /** Returns the datagrams sent, failed and received so far. */
    public long[] counts() {
        return new long[] {sent.get(), failed.get(), received.get()};
    }

    private void readLoop() {
        byte[] buf = new byte[2048];
        while (!closed) {
            DatagramPacket p = new DatagramPacket(buf, buf.length);
            try {
                socket.receive(p);
            } catch (SocketException e) {
                return;  // closed
            } catch (IOException e) {
                continue;
            }
            if (!fromAnEndpoint(p.getAddress())) {
                continue;
            }
            received.incrementAndGet();
            for (InboundMessage m : Frames.decode(buf, p.getLength())) {
                try {
                    fromGcs.accept(m);
                } catch (RuntimeException e) {
                    LOG.log(System.Logger.Level.WARNING, "handling a ground station's "
                            + m.payload().getClass().getSimpleName() + " failed", e);
                }
            }
        }
    }

    private boolean fromAnEndpoint(InetAddress from) {
        for (GcsEndpoint e : endpoints) {
            if (e.address().getAddress().equals(from)) {
                return true;
            }
        }
        return false;
    }

    @Override
    public void close() {
        closed = true;
        socket.close();
        try {
            reader.join(1000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
