package org.mbcap.control;

import java.io.Closeable;
import java.io.IOException;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.SocketTimeoutException;
import java.util.Optional;
import org.mbcap.net.Radio;

/**
 * The control protocol's UDP socket: bound to the control port of every interface with
 * address reuse (the UAVs, the simulator and a companion on one host all bind it, and each
 * hears every broadcast), sending to the network's broadcast address on that port, as the
 * beacons do (reference §2.3). It hears its own broadcasts; the inbox ignores them by kind.
 */
public final class ControlSocket implements Radio, Closeable {

    /** One datagram received, with the address it came from. */
    public record Received(int length, InetAddress from) {
    }

    private final DatagramSocket socket;
    private final InetSocketAddress destination;

    private ControlSocket(DatagramSocket socket, InetSocketAddress destination) {
        this.socket = socket;
        this.destination = destination;
    }

    /**
     * Opens the control port {@code port} on every interface, broadcasting to {@code
     * broadcast} (for example 192.168.1.255, or 127.255.255.255 to stay on this host).
     *
     * @throws IOException with a message naming the port when it cannot be opened
     */
    public static ControlSocket open(InetAddress broadcast, int port) throws IOException {
        DatagramSocket socket = new DatagramSocket(null);
        try {
            socket.setReuseAddress(true);
            socket.setBroadcast(true);
            socket.bind(new InetSocketAddress(port));
        } catch (IOException e) {
            socket.close();
            throw new IOException("cannot open UDP port " + port + " for the control protocol: "
                    + e.getMessage(), e);
        }
        return new ControlSocket(socket, new InetSocketAddress(broadcast, port));
    }

    @Override
    public void broadcast(byte[] data, int offset, int length) throws IOException {
        socket.send(new DatagramPacket(data, offset, length, destination));
    }

    /**
     * Waits up to {@code timeoutMillis} (0: forever) for a datagram, copies it into {@code
     * buffer} (truncating what does not fit: give one byte more than the largest datagram
     * accepted to tell oversized ones) and returns it, or empty on timeout.
     *
     * @throws IOException when the socket is closed or fails
     */
    public Optional<Received> receive(byte[] buffer, int timeoutMillis) throws IOException {
        DatagramPacket packet = new DatagramPacket(buffer, buffer.length);
        socket.setSoTimeout(timeoutMillis);
        try {
            socket.receive(packet);
        } catch (SocketTimeoutException e) {
            return Optional.empty();
        }
        return Optional.of(new Received(packet.getLength(), packet.getAddress()));
    }

    /** Returns the local port. */
    public int localPort() {
        return socket.getLocalPort();
    }

    /** Returns where messages go. */
    public InetSocketAddress destination() {
        return destination;
    }

    /** Tells whether it is closed. */
    public boolean isClosed() {
        return socket.isClosed();
    }

    /** Closes the socket; a thread blocked in {@link #receive} gets an IOException. */
    @Override
    public void close() {
        socket.close();
    }
}
