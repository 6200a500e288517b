package org.mbcap.beacon;

import java.nio.charset.StandardCharsets;
import java.security.GeneralSecurityException;
import java.util.Arrays;
import java.util.HexFormat;
import javax.crypto.Mac;
import javax.crypto.spec.SecretKeySpec;

/**
 * The key that signs beacons (issue 7, "Authenticated beacons"): a 32-bit key id the trailer
 * names, and a secret derived from the fleet key, so the key that signs beacons is never the
 * key that signs commands (domain separation: HMAC-SHA256(fleet key, {@value #LABEL})).
 */
public final class BeaconKey {

    /** What the beacon secret is derived with. */
    public static final String LABEL = "mbcap beacon key v1";
    /** HMAC-SHA256. */
    static final String ALGORITHM = "HmacSHA256";

    private final int id;
    private final byte[] secret;

    private BeaconKey(int id, byte[] secret) {
        this.id = id;
        this.secret = secret.clone();
    }

    /**
     * Derives the beacon key of the fleet whose key has id {@code keyId} and secret
     * {@code fleetSecret} (at least 16 bytes).
     */
    public static BeaconKey derive(int keyId, byte[] fleetSecret) {
        if (fleetSecret.length < 16) {
            throw new IllegalArgumentException("a fleet secret has at least 16 bytes");
        }
        Mac mac = newMac(fleetSecret);
        return new BeaconKey(keyId, mac.doFinal(LABEL.getBytes(StandardCharsets.US_ASCII)));
    }

    /**
     * Returns the key of id {@code keyId} whose secret is {@code derivedSecret}, the HMAC of
     * {@link #LABEL} under the fleet key (as {@code FleetKey.beaconKey()} computes it).
     */
    public static BeaconKey of(int keyId, byte[] derivedSecret) {
        if (derivedSecret.length < 16) {
            throw new IllegalArgumentException("a beacon secret has at least 16 bytes");
        }
        return new BeaconKey(keyId, derivedSecret);
    }

    /** Returns the key id the trailer names. */
    public int id() {
        return id;
    }

    /** Returns a new HMAC-SHA256 keyed with this key; Mac instances are not thread-safe. */
    Mac newMac() {
        return newMac(secret);
    }

    private static Mac newMac(byte[] key) {
        try {
            Mac mac = Mac.getInstance(ALGORITHM);
            mac.init(new SecretKeySpec(key, ALGORITHM));
            return mac;
        } catch (GeneralSecurityException e) {
            throw new IllegalStateException("the JDK has no " + ALGORITHM, e);
        }
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof BeaconKey k && k.id == id && Arrays.equals(k.secret, secret);
    }

    @Override
    public int hashCode() {
        return id;
    }

    @Override
    public String toString() {
        return "BeaconKey[id=" + HexFormat.of().toHexDigits(id) + "]";  // never the secret
    }
}
