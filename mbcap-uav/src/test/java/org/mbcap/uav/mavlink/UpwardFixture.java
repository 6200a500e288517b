package org.mbcap.uav.mavlink;

import org.mbcap.uav.UavIds;

/** A deliberate violation for {@code UavLayersTest}: the link reaching up into the wiring. */
public final class UpwardFixture {

    /** Names the ids. */
    public String name(UavIds ids) {
        return ids.toString();
    }
}
