package org.mbcap.sim.scenario;

import java.util.Set;
import java.util.TreeSet;

/**
 * Beacon authentication in a run (issue 7; docs/security.md): whether the UAVs sign their
 * beacons with the fleet's beacon key, whether they ignore beacons that are not properly
 * signed, and which UAVs fly without a key (to show that signed and unsigned UAVs fly
 * together when signing is not required).
 *
 * @param signed whether UAVs sign their beacons
 * @param required whether UAVs ignore unsigned, wrongly signed and replayed beacons
 * @param unsignedUavs UAVs that hold no key (they neither sign nor check)
 */
public record BeaconAuthSpec(boolean signed, boolean required, Set<Long> unsignedUavs) {

    /** Beacons as in paper Fig. 3, unsigned. */
    public static final BeaconAuthSpec OFF = new BeaconAuthSpec(false, false, Set.of());

    /** Checks that requiring signatures comes with signing. */
    public BeaconAuthSpec {
        if (required && !signed) {
            throw new IllegalArgumentException("requiring signed beacons needs signing");
        }
        unsignedUavs = Set.copyOf(new TreeSet<>(unsignedUavs));
    }

    /** Tells whether UAV {@code id} holds the beacon key. */
    public boolean holdsKey(long id) {
        return signed && !unsignedUavs.contains(id);
    }
}
