package org.mbcap.uav;

import java.nio.file.Path;
import java.util.Optional;
import org.mbcap.control.FleetKey;
import org.mbcap.control.FleetKeyException;
import picocli.CommandLine.Option;

/**
 * The fleet-key options of a UAV, one picocli mixin for the deployment jar and the
 * simulator's real-time UAVs, which take the key alike (docs/security.md). The companion, at
 * the other end of the control protocol, signs commands and has options of its own.
 */
public final class FleetKeyOptions {

    @Option(names = "--fleet-key", paramLabel = "FILE", description = "The fleet key "
            + "(mbcap-companion keygen): signs beacons and status, authenticates commands, "
            + "and makes the UAV ignore beacons and commands not signed with it.")
    private Path fleetKey;

    @Option(names = "--insecure", description = "Bench tests and mixed fleets only (logged): "
            + "with --fleet-key, also accept unsigned beacons; without a key, answer the "
            + "control protocol unsigned. A UAV answers it with one of the two only.")
    private boolean insecure;

    /** Tells whether either option was given. */
    public boolean given() {
        return fleetKey != null || insecure;
    }

    /** Tells whether a key file was given. */
    public boolean hasKey() {
        return fleetKey != null;
    }

    /** Tells whether --insecure was given. */
    public boolean insecure() {
        return insecure;
    }

    /** Tells whether unsigned beacons are accepted beside signed ones (key and --insecure). */
    public boolean acceptsUnsigned() {
        return fleetKey != null && insecure;
    }

    /** Returns what to give ("--fleet-key FILE ... or --insecure") when neither was, else empty. */
    public Optional<String> missing() {
        return given() ? Optional.empty() : Optional.of("--fleet-key FILE (made with "
                + "mbcap-companion keygen) or, for bench tests, --insecure");
    }

    /**
     * Reads the key, if one was given.
     *
     * @throws FleetKeyException naming the file and what is wrong with it
     */
    public Optional<FleetKey> read() throws FleetKeyException {
        return fleetKey == null ? Optional.empty() : Optional.of(FleetKey.read(fleetKey));
    }
}
