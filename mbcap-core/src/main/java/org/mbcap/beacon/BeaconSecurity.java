package org.mbcap.beacon;

import java.util.List;
import java.util.Objects;
import java.util.Optional;

/**
 * How a UAV authenticates beacons (issue 7; docs/security.md): with a key it signs its own and
 * checks the signed ones it hears; {@code required} makes it ignore unsigned, unknown-key,
 * wrongly signed and replayed beacons (all counted).
 *
 * @param key the beacon key, if the UAV holds one
 * @param required whether unsigned beacons are ignored (needs a key)
 * @param firstCounter the counter of the first beacon sent
 */
public record BeaconSecurity(Optional<BeaconKey> key, boolean required, long firstCounter) {

    /** No authentication: beacons as in paper Fig. 3. */
    public static final BeaconSecurity NONE = new BeaconSecurity(Optional.empty(), false, 0);

    /** Checks that requiring authentication comes with a key. */
    public BeaconSecurity {
        Objects.requireNonNull(key, "key");
        if (required && key.isEmpty()) {
            throw new IllegalArgumentException("requiring signed beacons needs a beacon key");
        }
    }

    /** Signs and checks with {@code key}; {@code required} ignores unsigned beacons. */
    public static BeaconSecurity signed(BeaconKey key, boolean required, long firstCounter) {
        return new BeaconSecurity(Optional.of(key), required, firstCounter);
    }

    /** Returns a signer for a sender using {@code codec}, if there is a key. */
    public Optional<BeaconSigner> signer(BeaconCodec codec) {
        return key.map(k -> new BeaconSigner(k, codec, firstCounter));
    }

    /** Returns a verifier for a receiver using {@code codec}, if there is a key. */
    public Optional<BeaconVerifier> verifier(BeaconCodec codec) {
        return key.map(k -> new BeaconVerifier(codec, List.of(k), required));
    }
}
