package org.mbcap.companion;

import java.io.Closeable;
import java.io.IOException;
import java.net.InetAddress;
import java.security.SecureRandom;
import java.time.InstantSource;
import java.util.Optional;
import java.util.Set;
import org.mbcap.control.Command;
import org.mbcap.control.ControlCodec;
import org.mbcap.control.ControlInbox;
import org.mbcap.control.ControlProtocol;
import org.mbcap.control.ControlSecurity;
import org.mbcap.control.ControlSocket;
import org.mbcap.control.Envelope;
import org.mbcap.control.InboxStats;
import org.mbcap.control.MessageCounter;
import org.mbcap.control.MessageType;

/**
 * The companion's end of the control protocol (docs/protocol.md): one UDP socket on the
 * control port, commands signed and counted under this companion's id, status and acks checked
 * by an inbox (bad ones dropped, counted, logged). Not thread-safe: one command uses it.
 */
final class FleetLink implements Closeable {

    /** One message heard, with where it came from and when [System.nanoTime]. */
    record Heard(Envelope envelope, InetAddress from, long atNanos) {
    }

    private final ControlSocket socket;
    private final ControlCodec codec;
    private final ControlInbox inbox;
    private final MessageCounter counter;
    private final long companionId;
    private final byte[] buffer = new byte[ControlProtocol.MAX_DATAGRAM_BYTES + 1];

    private FleetLink(ControlSocket socket, ControlSecurity security, long companionId) {
        this.socket = socket;
        this.codec = new ControlCodec(security);
        this.inbox = new ControlInbox("companion", codec, Set.of(MessageType.STATUS,
                MessageType.ACK), InstantSource.system());
        this.counter = new MessageCounter(InstantSource.system());
        this.companionId = companionId;
    }

    /**
     * Opens the control port {@code port}, broadcasting to {@code broadcast}; the companion
     * takes a random id, so two companions never share a counter.
     */
    static FleetLink open(InetAddress broadcast, int port, ControlSecurity security)
            throws IOException {
        long id = 1 + (new SecureRandom().nextLong() >>> 2);
        return new FleetLink(ControlSocket.open(broadcast, port), security, id);
    }

    /** Returns this companion's sender id. */
    long companionId() {
        return companionId;
    }

    /** Returns how the link authenticates. */
    ControlSecurity security() {
        return codec.security();
    }

    /** Returns the control port. */
    int port() {
        return socket.localPort();
    }

    /**
     * Signs and broadcasts {@code command} in a new message (new counter, current time). One
     * at a time: UAVs drop a counter not above the last they saw, so two callers' messages
     * must leave in their counters' order.
     */
    synchronized void send(Command command) throws IOException {
        byte[] bytes = codec.encode(new Envelope(companionId, counter.next(),
                System.currentTimeMillis(), command));
        socket.broadcast(bytes, 0, bytes.length);
    }

    /**
     * Waits up to {@code timeoutMillis} (at least 1) for the next status or ack that passes
     * every check; datagrams dropped meanwhile are counted in {@link #stats()}.
     */
    Optional<Heard> receive(long timeoutMillis) throws IOException {
        long end = System.nanoTime() + Math.max(1, timeoutMillis) * 1_000_000L;
        while (true) {
            long left = (end - System.nanoTime()) / 1_000_000L;
            if (left <= 0) {
                return Optional.empty();
            }
            Optional<ControlSocket.Received> got = socket.receive(buffer, (int) Math.min(left,
                    Integer.MAX_VALUE));
            if (got.isEmpty()) {
                return Optional.empty();
            }
            Optional<Envelope> e = inbox.accept(buffer, 0, got.get().length());
            if (e.isPresent()) {
                return Optional.of(new Heard(e.get(), got.get().from(), System.nanoTime()));
            }
        }
    }

    /** Returns what the inbox accepted, ignored and dropped. */
    InboxStats stats() {
        return inbox.stats();
    }

    @Override
    public void close() {
        socket.close();
    }
}
