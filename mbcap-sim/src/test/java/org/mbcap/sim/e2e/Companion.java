package org.mbcap.sim.e2e;

import java.io.IOException;
import java.time.InstantSource;
import java.util.HashSet;
import java.util.Optional;
import java.util.Set;
import org.mbcap.control.Ack;
import org.mbcap.control.Action;
import org.mbcap.control.Command;
import org.mbcap.control.ControlCodec;
import org.mbcap.control.ControlDecode;
import org.mbcap.control.ControlProtocol;
import org.mbcap.control.ControlSecurity;
import org.mbcap.control.ControlSocket;
import org.mbcap.control.Envelope;
import org.mbcap.control.FleetKey;
import org.mbcap.control.MessageCounter;
import org.mbcap.control.Outcome;
import org.mbcap.control.Target;

/**
 * The operator's side of the control protocol (docs/protocol.md), as mbcap-companion sends it:
 * signed commands broadcast on the UAVs' network, each waited for until every UAV addressed
 * has acknowledged it as done.
 */
final class Companion {

    /** The companion's sender id. */
    static final long ID = 0x7e57_c0deL;
    private static final long ACK_TIMEOUT_NANOS = 10_000_000_000L;

    private final ControlSocket socket;
    private final ControlCodec codec;
    /** From the wall clock, as mbcap-companion's: a UAV remembers counters across restarts. */
    private final MessageCounter counter = new MessageCounter(InstantSource.system());
    private long requestId = 100;
    private volatile byte[] firstSent;

    /** Commands through {@code socket}, signing with {@code key}. */
    Companion(ControlSocket socket, FleetKey key) {
        this.socket = socket;
        this.codec = new ControlCodec(ControlSecurity.signed(key));
    }

    /** Returns the datagram the last command was first sent in: what an eavesdropper keeps. */
    byte[] lastCommandSent() {
        return firstSent.clone();
    }

    /**
     * Broadcasts {@code action} for {@code target}, again every second as the companion does
     * (a repeat is executed once and answered alike), and waits up to 10 s for an
     * authenticated DONE from each of {@code uavs}.
     *
     * @throws IllegalStateException if one refuses or stays silent
     */
    void command(Action action, Target target, long... uavs) throws IOException {
        long request = ++requestId;
        Set<Long> waiting = new HashSet<>();
        for (long u : uavs) {
            waiting.add(u);
        }
        byte[] buf = new byte[ControlProtocol.MAX_DATAGRAM_BYTES + 1];
        long deadline = System.nanoTime() + ACK_TIMEOUT_NANOS;
        long start = System.nanoTime();
        long sendAt = start;
        while (!waiting.isEmpty() && System.nanoTime() < deadline) {
            if (System.nanoTime() >= sendAt) {
                byte[] data = codec.encode(new Envelope(ID, counter.next(),
                        System.currentTimeMillis(), new Command(request, action, target)));
                socket.broadcast(data, 0, data.length);
                if (sendAt == start) {
                    firstSent = data;
                }
                sendAt += 1_000_000_000L;
            }
            Optional<ControlSocket.Received> r = socket.receive(buf, 200);
            if (r.isPresent() && codec.decode(buf, 0, r.get().length())
                    instanceof ControlDecode.Decoded d && d.authenticated()
                    && d.envelope().message() instanceof Ack a && a.commanderId() == ID
                    && a.requestId() == request) {
                if (a.outcome() != Outcome.DONE) {
                    throw new IllegalStateException(action + " refused by UAV "
                            + d.envelope().senderId() + ": " + a.detail());
                }
                waiting.remove(d.envelope().senderId());
            }
        }
        if (!waiting.isEmpty()) {
            throw new IllegalStateException(action + ": no acknowledgement in 10 s from UAVs "
                    + waiting);
        }
    }
}
