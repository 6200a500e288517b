package org.mbcap.sim.sitl;

/**
 * One ground-station connection as the vehicle sees it: where a reply goes. Sending never
 * blocks (a session queues the message for its writer thread).
 */
public interface Link {

    /** Queues a MAVLink payload (a dronefleet message object) for this link. */
    void send(Object payload);
}
