package org.mbcap.sim.cli;

import java.io.IOException;
import java.net.InetAddress;
import java.net.UnknownHostException;
import java.util.Optional;
import org.mbcap.control.ControlProtocol;
import org.mbcap.control.ControlSecurity;
import org.mbcap.control.ControlSocket;
import org.mbcap.control.FleetKeyException;
import org.mbcap.sim.scenario.ControlSettings;
import org.mbcap.uav.FleetKeyOptions;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * The options that make the UAVs of a real-time run answer the fleet companion's control
 * protocol (docs/protocol.md), as the deployment jar does: any of them turns it on.
 */
public final class ControlOptions {

    /** A combination of options that cannot work; the message says what to give. */
    public static final class UsageException extends Exception {
        UsageException(String message) {
            super(message);
        }
    }

    @Option(names = "--control-port", paramLabel = "PORT", description = "With --realtime: "
            + "answer mbcap-companion on this UDP port (default "
            + ControlProtocol.DEFAULT_PORT + " once any control option is given).")
    private Integer port;

    @Option(names = "--control-broadcast", paramLabel = "ADDRESS", description = "Where status "
            + "and acks are broadcast (default: ${DEFAULT-VALUE}, this host only).",
            defaultValue = "127.255.255.255")
    private String broadcast;

    @Mixin
    private FleetKeyOptions keys;

    @Option(names = "--wait-start", description = "Keep the UAVs on the ground until "
            + "mbcap-companion sends setup and start; each takes off its start delay later.")
    private boolean waitStart;

    /** Tells whether the UAVs wait on the ground for the companion's start. */
    boolean waitsForStart() {
        return waitStart;
    }

    /** Tells whether any control option was given. */
    boolean requested() {
        return port != null || keys.given() || waitStart;
    }

    /**
     * Opens the control port if asked.
     *
     * @throws UsageException if the options do not fit together
     * @throws FleetKeyException if the key file is wrong
     * @throws IOException if the port cannot be opened
     */
    Optional<ControlSettings> open(boolean realtime, String software) throws UsageException,
            FleetKeyException, IOException {
        if (!requested()) {
            return Optional.empty();
        }
        if (!realtime) {
            throw new UsageException("the control protocol (--control-port, --fleet-key, "
                    + "--insecure, --wait-start) needs --realtime");
        }
        Optional<String> missing = keys.missing();
        if (missing.isPresent()) {
            throw new UsageException("the control protocol needs " + missing.get());
        }
        int p = port != null ? port : ControlProtocol.DEFAULT_PORT;
        if (p < 1 || p > 65535) {
            throw new UsageException("--control-port must be 1-65535, was " + p);
        }
        InetAddress address;
        try {
            address = InetAddress.getByName(broadcast);
        } catch (UnknownHostException e) {
            throw new UsageException("--control-broadcast: unknown address " + broadcast);
        }
        ControlSecurity security = keys.read().map(ControlSecurity::signed)
                .orElseGet(ControlSecurity::insecure);
        return Optional.of(new ControlSettings(ControlSocket.open(address, p), security,
                waitStart, software, keys.acceptsUnsigned()));
    }

    /** Returns the line the run prints about its control protocol. */
    String describe(ControlSettings c) {
        String beacons = c.security().isInsecure() ? "" : c.acceptUnsignedBeacons()
                ? "; beacons signed, unsigned ones accepted too (INSECURE: anyone may make a "
                        + "UAV stop)" : "; beacons signed, unsigned ones ignored";
        return "Control protocol on UDP port " + c.socket().localPort() + " (broadcast "
                + c.socket().destination().getAddress().getHostAddress() + "), "
                + c.security().describe() + beacons + (c.waitStart() ? "; waiting for setup "
                        + "and start from mbcap-companion" : "");
    }
}
