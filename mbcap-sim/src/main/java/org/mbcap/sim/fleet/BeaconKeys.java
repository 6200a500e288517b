package org.mbcap.sim.fleet;

import org.mbcap.beacon.BeaconKey;
import org.mbcap.beacon.BeaconSecurity;
import org.mbcap.sim.engine.RandomStreams;
import org.mbcap.sim.scenario.BeaconAuthSpec;
import org.mbcap.sim.scenario.Scenario;

/**
 * The beacon signing of a simulated fleet (scenario {@code beaconAuth}, docs/security.md): the
 * fleet key is drawn from the run seed, a stand-in for the key file every real UAV holds.
 */
public final class BeaconKeys {

    private BeaconKeys() {
    }

    /** Returns how UAV {@code id} signs and checks beacons in {@code scenario}. */
    public static BeaconSecurity of(Scenario scenario, RandomStreams streams, long id) {
        BeaconAuthSpec auth = scenario.beaconAuth();
        if (!auth.holdsKey(id)) {
            return BeaconSecurity.NONE;
        }
        byte[] secret = new byte[32];
        streams.stream("fleet-key").nextBytes(secret);
        return BeaconSecurity.signed(BeaconKey.derive(1, secret), auth.required(), 1);
    }
}
