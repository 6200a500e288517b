package org.mbcap.uav.mavlink;

import java.io.BufferedInputStream;
import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.net.Socket;

/** A TCP connection to a MAVLink server (SITL's port 5760, a telemetry bridge). */
final class TcpTransport implements Transport {

    private static final int CONNECT_TIMEOUT_MS = 2000;

    private final Socket socket;
    private final InputStream in;
    private final OutputStream out;
    private final String description;

    private TcpTransport(Socket socket) throws IOException {
        this.socket = socket;
        this.in = new BufferedInputStream(socket.getInputStream());
        this.out = new BufferedOutputStream(socket.getOutputStream());
        this.description = "tcp " + socket.getRemoteSocketAddress() + " from local port "
                + socket.getLocalPort();
    }

    static TcpTransport open(LinkSpec.Tcp spec) throws IOException {
        Socket s = new Socket();
        try {
            s.setTcpNoDelay(true);  // a command should not wait for Nagle (notes §1.7)
            s.connect(new InetSocketAddress(spec.host(), spec.port()), CONNECT_TIMEOUT_MS);
            return new TcpTransport(s);
        } catch (IOException e) {
            s.close();
            throw new IOException("cannot connect to " + spec.host() + ":" + spec.port() + ": "
                    + e.getMessage(), e);
        }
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
        try {
            socket.close();
        } catch (IOException ignored) {
            // Closing is best effort; the reader ends either way.
        }
    }
}
