package org.mbcap.companion;

import java.io.IOException;
import java.net.Inet4Address;
import java.net.InetAddress;
import java.net.UnknownHostException;
import java.nio.file.Path;
import java.time.Duration;
import org.mbcap.control.ControlProtocol;
import org.mbcap.control.ControlSecurity;
import org.mbcap.control.FleetKey;
import org.mbcap.control.FleetKeyException;
import picocli.CommandLine.Option;

/** How the companion reaches the fleet: the control port, the broadcast address and the key. */
final class LinkOptions {

    /** A combination of options that cannot work; the message says what to give. */
    static final class UsageException extends Exception {
        UsageException(String message) {
            super(message);
        }
    }

    @Option(names = {"-k", "--fleet-key"}, paramLabel = "FILE", description = "The fleet key "
            + "(keygen) that signs commands and checks status.")
    private Path fleetKey;

    @Option(names = "--insecure", description = "Send unsigned commands and accept unsigned "
            + "status: only for UAVs run with --insecure on a bench.")
    private boolean insecure;

    @Option(names = "--port", paramLabel = "PORT", description = "The control protocol's UDP "
            + "port (default: ${DEFAULT-VALUE}).", defaultValue = "" + ControlProtocol.DEFAULT_PORT)
    private int port;

    @Option(names = "--broadcast", paramLabel = "ADDRESS", description = "Where commands are "
            + "broadcast: the UAVs' network, for example 192.168.1.255 (default: "
            + "${DEFAULT-VALUE}, this host only).", defaultValue = "127.255.255.255")
    private String broadcast;

    @Option(names = "--window", paramLabel = "SECONDS", description = "Accept status sent "
            + "within this many seconds of this computer's clock (default: ${DEFAULT-VALUE}).",
            defaultValue = "30")
    private double windowSeconds;

    /**
     * Opens the link.
     *
     * @throws UsageException if the options do not fit together
     * @throws FleetKeyException if the key file is wrong
     * @throws IOException if the port cannot be opened
     */
    FleetLink open() throws UsageException, FleetKeyException, IOException {
        if (fleetKey == null && !insecure) {
            throw new UsageException("give --fleet-key FILE (make one with keygen) or, for "
                    + "UAVs run with --insecure on a bench, --insecure");
        }
        if (fleetKey != null && insecure) {
            throw new UsageException("give --fleet-key or --insecure, not both");
        }
        if (port < 1 || port > 65535) {
            throw new UsageException("--port must be 1-65535, was " + port);
        }
        if (!(windowSeconds > 0) || windowSeconds > 3600) {
            throw new UsageException("--window must be > 0 and <= 3600 s, was " + windowSeconds);
        }
        InetAddress address;
        try {
            address = InetAddress.getByName(broadcast);
        } catch (UnknownHostException e) {
            throw new UsageException("--broadcast: unknown address " + broadcast);
        }
        if (!(address instanceof Inet4Address)) {
            throw new UsageException("--broadcast " + broadcast + ": an IPv4 broadcast address "
                    + "is needed, the UAVs' network's (e.g. 192.168.1.255)");
        }
        Duration window = Duration.ofMillis(Math.round(windowSeconds * 1000));
        ControlSecurity security = insecure ? ControlSecurity.insecure()
                : ControlSecurity.signed(FleetKey.read(fleetKey), window);
        return FleetLink.open(address, port, security);
    }
}
