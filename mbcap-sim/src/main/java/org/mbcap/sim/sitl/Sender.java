package org.mbcap.sim.sitl;

/**
 * Who sent a message: the link it came on and the MAVLink system and component of its origin.
 *
 * @param link the connection to answer on
 * @param systemId the origin's sysid
 * @param componentId the origin's compid
 */
public record Sender(Link link, int systemId, int componentId) {

    /** Tells whether {@code other} is the same origin on the same link. */
    public boolean sameAs(Sender other) {
        return other != null && link == other.link && systemId == other.systemId
                && componentId == other.componentId;
    }
}
