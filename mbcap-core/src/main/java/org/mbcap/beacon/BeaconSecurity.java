package org.mbcap.beacon;

import java.util.List;
import java.util.Objects;
import java.util.Optional;

/**
 * How a UAV authenticates beacons (docs/security.md): with a key it signs its own and checks
 * the signed ones it hears; {@code required} (the default of a UAV given a fleet key) makes it
 * ignore unsigned, unknown-key, wrongly signed and replayed beacons (all counted).
 *
 * @param key the beacon key, if the UAV holds one
 * @param required whether unsigned beacons are ignored (needs a key)
 * @param epoch the epoch its beacons carry this start (an unsigned 32-bit number, above the
 *     one of its last start: {@link BeaconTrailer})
 */
public record BeaconSecurity(Optional<BeaconKey> key, boolean required, int epoch) {

    /** No authentication: beacons as in paper Fig. 3. */
    public static final BeaconSecurity NONE = new BeaconSecurity(Optional.empty(), false, 0);

    /** Checks that requiring authentication comes with a key. */
    public BeaconSecurity {
        Objects.requireNonNull(key, "key");
        if (required && key.isEmpty()) {
            throw new IllegalArgumentException("requiring signed beacons needs a beacon key");
        }
    }

    /** Signs and checks with {@code key} in {@code epoch}; {@code required} ignores unsigned. */
    public static BeaconSecurity signed(BeaconKey key, boolean required, int epoch) {
        return new BeaconSecurity(Optional.of(key), required, epoch);
    }

    /** Returns a signer for a sender using {@code codec}, if there is a key. */
    public Optional<BeaconSigner> signer(BeaconCodec codec) {
        return key.map(k -> new BeaconSigner(k, codec, epoch));
    }

    /** Returns a verifier for a receiver using {@code codec}, if there is a key. */
    public Optional<BeaconVerifier> verifier(BeaconCodec codec) {
        return key.map(k -> new BeaconVerifier(codec, List.of(k), required));
    }
}
