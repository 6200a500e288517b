package org.mbcap.sim.e2e;

import java.io.IOException;
import java.net.InetAddress;
import java.util.concurrent.atomic.AtomicLong;
import org.mbcap.control.ControlCodec;
import org.mbcap.control.ControlDecode;
import org.mbcap.control.ControlProtocol;
import org.mbcap.control.ControlSecurity;
import org.mbcap.control.ControlSocket;
import org.mbcap.control.FleetKey;
import org.mbcap.control.StatusReport;

/**
 * Listens, on a socket of its own beside the companion's, to one UAV's authenticated status
 * and counts how often it said its logs fail and how often they were fine.
 */
final class StatusWatch implements AutoCloseable {

    private final ControlSocket socket;
    private final ControlCodec codec;
    private final long uav;
    private final AtomicLong failing = new AtomicLong();
    private final AtomicLong fine = new AtomicLong();
    private final Thread reader;

    private StatusWatch(ControlSocket socket, FleetKey key, long uav) {
        this.socket = socket;
        this.codec = new ControlCodec(ControlSecurity.signed(key));
        this.uav = uav;
        this.reader = new Thread(this::read, "status-watch");
        reader.setDaemon(true);
    }

    /** Starts watching {@code uav} on the port and network of {@code companion}. */
    static StatusWatch start(ControlSocket companion, FleetKey key, long uav)
            throws IOException {
        InetAddress broadcast = companion.destination().getAddress();
        StatusWatch w = new StatusWatch(ControlSocket.open(broadcast, companion.localPort()),
                key, uav);
        w.reader.start();
        return w;
    }

    /** Returns the statuses that said the logs fail. */
    long failing() {
        return failing.get();
    }

    /** Returns the statuses that said the logs are fine. */
    long fine() {
        return fine.get();
    }

    private void read() {
        byte[] buf = new byte[ControlProtocol.MAX_DATAGRAM_BYTES + 1];
        while (!socket.isClosed()) {
            try {
                var r = socket.receive(buf, 500);
                if (r.isPresent() && codec.decode(buf, 0, r.get().length())
                        instanceof ControlDecode.Decoded d && d.authenticated()
                        && d.envelope().senderId() == uav
                        && d.envelope().message() instanceof StatusReport s) {
                    (s.logFailing() ? failing : fine).incrementAndGet();
                }
            } catch (IOException e) {
                return;
            }
        }
    }

    @Override
    public void close() {
        socket.close();
    }
}
