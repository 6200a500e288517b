package org.mbcap.net;

import java.io.Closeable;
import java.io.IOException;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.SocketException;
import java.util.concurrent.atomic.AtomicLong;

/**
 * Beacons over real UDP broadcast, as the reference sends them on a UAV (reference §2.3): one
 * socket bound to the beacon port on every interface, with address reuse so several processes
 * of one host can listen (as the companion does next to a UAV), sending to the broadcast
 * address of the ad-hoc network. It hears its own broadcasts too; the beacon table drops
 * them by id.
 */
public final class UdpBroadcastRadio implements Radio, DatagramSource, Closeable {

    /** The reference's beacon port. */
    public static final int DEFAULT_PORT = 14650;
    /** The reference's default broadcast address. */
    public static final String DEFAULT_BROADCAST = "192.168.1.255";
    /** Receive buffer asked of the kernel: the reference's 163840 B (Raspberry Pi default). */
    public static final int RECEIVE_BUFFER_BYTES = 163_840;

    private final DatagramSocket socket;
    private final InetSocketAddress destination;
    private final AtomicLong sent = new AtomicLong();
    private final AtomicLong received = new AtomicLong();

    private UdpBroadcastRadio(DatagramSocket socket, InetSocketAddress destination) {
        this.socket = socket;
        this.destination = destination;
    }

    /**
     * Opens a socket on {@code port} of every interface that broadcasts to {@code broadcast}
     * (for example 192.168.1.255, or 127.255.255.255 to stay on this host) on the same port.
     */
    public static UdpBroadcastRadio open(InetAddress broadcast, int port) throws IOException {
        return open(new InetSocketAddress(port), new InetSocketAddress(broadcast, port));
    }

    /** Opens a socket bound to {@code bind} that broadcasts to {@code destination}. */
    public static UdpBroadcastRadio open(InetSocketAddress bind, InetSocketAddress destination)
            throws IOException {
        DatagramSocket socket = new DatagramSocket(null);
        try {
            socket.setReuseAddress(true);
            socket.setBroadcast(true);
            trySetReceiveBuffer(socket);
            socket.bind(bind);
        } catch (IOException e) {
            socket.close();
            throw new IOException("cannot open UDP port " + bind + ": " + e.getMessage(), e);
        }
        return new UdpBroadcastRadio(socket, destination);
    }

    private static void trySetReceiveBuffer(DatagramSocket socket) {
        try {
            socket.setReceiveBufferSize(RECEIVE_BUFFER_BYTES);
        } catch (SocketException ignored) {
            // The kernel keeps its default; beacons still flow.
        }
    }

    @Override
    public void broadcast(byte[] data, int offset, int length) throws IOException {
        socket.send(new DatagramPacket(data, offset, length, destination));
        sent.incrementAndGet();
    }

    @Override
    public int receive(byte[] buffer) throws IOException {
        DatagramPacket packet = new DatagramPacket(buffer, buffer.length);
        socket.receive(packet);
        received.incrementAndGet();
        return packet.getLength();
    }

    /** Returns the local port (useful when bound to port 0). */
    public int localPort() {
        return socket.getLocalPort();
    }

    /** Returns where beacons go. */
    public InetSocketAddress destination() {
        return destination;
    }

    /** Returns the datagrams sent so far. */
    public long sentCount() {
        return sent.get();
    }

    /** Returns the datagrams received so far (own broadcasts included). */
    public long receivedCount() {
        return received.get();
    }

    /** Closes the socket; a thread blocked in {@link #receive} gets an IOException. */
    @Override
    public void close() {
        socket.close();
    }
}
