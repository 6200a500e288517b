package org.mbcap.uav.mavlink;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetSocketAddress;
import java.net.SocketAddress;

/**
 * MAVLink over UDP, which io.dronefleet does not provide (notes §1.7, issues #35 and #81): the
 * input serves the bytes of one datagram after another; the output collects a packet and sends
 * it as one datagram on flush. As a client ({@code udp:HOST:PORT}) it sends to a fixed peer; as
 * a server ({@code udpin:PORT}) it locks to the first sender heard, or to the peer given
 * ({@code udpin:PORT@HOST[:PORT]}), drops what anyone else sends, and sends nothing until its
 * peer has been heard (issue 23: it answered whoever sent last, from anywhere).
 */
final class UdpTransport implements Transport {

    private static final int MAX_DATAGRAM = 65_507;

    private final DatagramSocket socket;
    private final boolean fixedPeer;
    /** With udpin: the host (and port, unless 0) a peer must send from; null for any. */
    private final InetSocketAddress allowed;
    private volatile SocketAddress peer;
    private volatile long foreign;
    private final InputStream in = new DatagramInput();
    private final OutputStream out = new DatagramOutput();
    private final String description;

    private UdpTransport(DatagramSocket socket, SocketAddress peer, InetSocketAddress allowed,
            String description) {
        this.socket = socket;
        this.fixedPeer = peer != null;
        this.peer = peer;
        this.allowed = allowed;
        this.description = description;
    }

    static UdpTransport open(LinkSpec.Udp spec) throws IOException {
        InetSocketAddress to = new InetSocketAddress(spec.host(), spec.port());
        if (to.isUnresolved()) {
            throw new IOException("cannot resolve host " + spec.host());
        }
        DatagramSocket s = new DatagramSocket(0);
        return new UdpTransport(s, to, null, "udp to " + to + " from local port "
                + s.getLocalPort());
    }

    static UdpTransport open(LinkSpec.UdpIn spec) throws IOException {
        InetSocketAddress allowed = null;
        if (!spec.peerHost().isEmpty()) {
            allowed = new InetSocketAddress(spec.peerHost(), spec.peerPort());
            if (allowed.isUnresolved()) {
                throw new IOException("cannot resolve host " + spec.peerHost());
            }
        }
        DatagramSocket s = new DatagramSocket(null);
        try {
            s.setReuseAddress(true);
            s.bind(new InetSocketAddress(spec.bindHost(), spec.port()));
        } catch (IOException e) {
            s.close();
            throw new IOException("cannot listen on UDP " + spec.bindHost() + ":" + spec.port()
                    + ": " + e.getMessage(), e);
        }
        return new UdpTransport(s, null, allowed, "udp listening on " + s.getLocalSocketAddress()
                + (allowed == null ? ", locked to the first peer heard" : ", from "
                        + spec.peerHost() + (spec.peerPort() == 0 ? "" : ":" + spec.peerPort())
                        + " only"));
    }

    /** Returns the local port (useful when bound to port 0). */
    int localPort() {
        return socket.getLocalPort();
    }

    /** Returns the datagrams dropped because they came from another peer than the one. */
    long foreignDatagrams() {
        return foreign;
    }

    /** Tells whether a server accepts a datagram from {@code from}, locking on the first. */
    private boolean accepts(InetSocketAddress from) {
        if (fixedPeer) {
            return true;
        }
        if (allowed != null) {
            return allowed.getAddress().equals(from.getAddress())
                    && (allowed.getPort() == 0 || allowed.getPort() == from.getPort());
        }
        SocketAddress locked = peer;
        return locked == null || locked.equals(from);
    }

    @Override
    public InputStream input() {
        return in;
    }

    @Override
    public OutputStream output() {
        return out;
    }

    @Override
    public String describe() {
        return description;
    }

    @Override
    public void close() {
        socket.close();
    }

    /** Serves received datagrams byte by byte; blocks for the next one when empty. */
    private final class DatagramInput extends InputStream {
        private final byte[] buffer = new byte[MAX_DATAGRAM];
        private int pos;
        private int end;

        @Override
        public int read() throws IOException {
            fill();
            return buffer[pos++] & 0xFF;
        }

        @Override
        public int read(byte[] b, int off, int len) throws IOException {
            if (len == 0) {
                return 0;
            }
            fill();
            int n = Math.min(len, end - pos);
            System.arraycopy(buffer, pos, b, off, n);
            pos += n;
            return n;
        }

        @Override
        public int available() {
            return end - pos;
        }

        private void fill() throws IOException {
            while (pos >= end) {
                DatagramPacket p = new DatagramPacket(buffer, buffer.length);
                socket.receive(p);
                InetSocketAddress from = (InetSocketAddress) p.getSocketAddress();
                if (!accepts(from)) {
                    foreign++;  // one reader thread: a plain increment
                    continue;
                }
                if (!fixedPeer && peer == null) {
                    peer = from;
                }
                pos = 0;
                end = p.getLength();
            }
        }
    }

    /** Collects one packet and sends it as a datagram on flush. */
    private final class DatagramOutput extends OutputStream {
        private final ByteArrayOutputStream packet = new ByteArrayOutputStream(300);

        @Override
        public synchronized void write(int b) {
            packet.write(b);
        }

        @Override
        public synchronized void write(byte[] b, int off, int len) {
            packet.write(b, off, len);
        }

        @Override
        public synchronized void flush() throws IOException {
            if (packet.size() == 0) {
                return;
            }
            SocketAddress to = peer;
            try {
                if (to != null) {
                    byte[] bytes = packet.toByteArray();
                    socket.send(new DatagramPacket(bytes, bytes.length, to));
                }
            } finally {
                packet.reset();
            }
        }
    }
}
