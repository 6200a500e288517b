package org.mbcap.control;

import java.io.IOException;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import org.mbcap.runtime.Clock;

/**
 * Serves {@link ControlAgent}s on a {@link ControlSocket}: a listener thread hands every
 * datagram to every agent, and a status thread has each agent send its status every second
 * (reference §10: 1000 ms). One agent on a UAV; the simulator's UAVs share one endpoint. A
 * failing agent call is counted and logged, and the threads go on.
 */
public final class ControlEndpoint implements AutoCloseable {

    private static final System.Logger LOG = System.getLogger(ControlEndpoint.class.getName());

    private final ControlSocket socket;
    private final List<ControlAgent> agents;
    private final Clock clock;
    private final Thread listener;
    private final Thread status;
    private final AtomicLong failures = new AtomicLong();
    private volatile boolean running = true;

    private ControlEndpoint(ControlSocket socket, List<ControlAgent> agents, Clock clock) {
        this.socket = socket;
        this.agents = List.copyOf(agents);
        this.clock = clock;
        String prefix = this.agents.size() == 1 ? "uav-" + this.agents.get(0).id() + "-"
                : "fleet-";
        this.listener = new Thread(this::listen, prefix + "control");
        this.status = new Thread(this::sendStatus, prefix + "status");
        listener.setDaemon(true);
        status.setDaemon(true);
    }

    /**
     * Starts serving {@code agents} (which send through {@code socket}) on {@code socket},
     * timing the status on {@code clock}.
     */
    public static ControlEndpoint start(ControlSocket socket, List<ControlAgent> agents,
            Clock clock) {
        if (agents.isEmpty()) {
            throw new IllegalArgumentException("no agent to serve");
        }
        ControlEndpoint e = new ControlEndpoint(socket, agents, clock);
        e.listener.start();
        e.status.start();
        return e;
    }

    /** Returns how many agent calls threw (each was logged). */
    public long failures() {
        return failures.get();
    }

    /** Returns the agents served. */
    public List<ControlAgent> agents() {
        return agents;
    }

    /** Stops both threads and closes the socket. */
    @Override
    public void close() {
        running = false;
        status.interrupt();
        socket.close();
        try {
            status.join(TimeUnit.SECONDS.toMillis(5));
            listener.join(TimeUnit.SECONDS.toMillis(5));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void listen() {
        byte[] buffer = new byte[ControlProtocol.MAX_DATAGRAM_BYTES + 1];
        while (running) {
            int length;
            try {
                length = socket.receive(buffer, 0).map(ControlSocket.Received::length).orElse(-1);
            } catch (IOException e) {
                if (running) {
                    LOG.log(System.Logger.Level.WARNING, "control listener stopped: "
                            + e.getMessage());
                }
                return;
            }
            if (length < 0) {
                continue;
            }
            for (ControlAgent a : agents) {
                try {
                    a.onDatagram(buffer, 0, length);
                } catch (RuntimeException e) {
                    failures.incrementAndGet();
                    LOG.log(System.Logger.Level.ERROR, "UAV " + a.id() + ": control message "
                            + "handling failed", e);
                }
            }
        }
    }

    private void sendStatus() {
        long period = ControlProtocol.STATUS_PERIOD.toNanos();
        long next = clock.nanoTime();
        while (running) {
            for (ControlAgent a : agents) {
                try {
                    a.sendStatus();
                } catch (RuntimeException e) {
                    failures.incrementAndGet();
                    LOG.log(System.Logger.Level.ERROR, "UAV " + a.id() + ": status failed", e);
                }
            }
            next += period;
            long wait = next - clock.nanoTime();
            if (wait < 0) {
                next = clock.nanoTime();  // overrun: skip missed periods instead of bursting
                continue;
            }
            try {
                TimeUnit.NANOSECONDS.sleep(wait);
            } catch (InterruptedException e) {
                return;
            }
        }
    }
}
