package org.mbcap.uav;

import java.net.Inet4Address;
import java.net.InetAddress;
import java.net.InterfaceAddress;
import java.net.NetworkInterface;
import java.net.SocketException;
import java.net.UnknownHostException;
import org.mbcap.net.UdpBroadcastRadio;

/**
 * Where beacons are broadcast: an IPv4 broadcast address and the beacon port (reference
 * §2.3: 192.168.1.255, port 14650).
 *
 * @param broadcast the broadcast address
 * @param port the UDP port every UAV listens on
 */
public record BeaconTarget(InetAddress broadcast, int port) {

    /** The reference's defaults. */
    public static BeaconTarget defaults() {
        try {
            return new BeaconTarget(InetAddress.getByName(UdpBroadcastRadio.DEFAULT_BROADCAST),
                    UdpBroadcastRadio.DEFAULT_PORT);
        } catch (UnknownHostException e) {
            throw new IllegalStateException(e);
        }
    }

    /** Checks the port. */
    public BeaconTarget {
        if (broadcast == null || port < 1 || port > 65535) {
            throw new IllegalArgumentException("a broadcast address and a port 1..65535");
        }
    }

    /**
     * Reads {@code --broadcast ADDRESS[:PORT]}.
     *
     * @throws IllegalArgumentException naming the option and what is wrong
     */
    public static BeaconTarget parse(String text) {
        String t = text.trim();
        int colon = t.lastIndexOf(':');
        String host = colon < 0 ? t : t.substring(0, colon);
        int port = UdpBroadcastRadio.DEFAULT_PORT;
        if (colon >= 0) {
            try {
                port = Integer.parseInt(t.substring(colon + 1));
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("--broadcast '" + text + "': the port is not "
                        + "a number; expected ADDRESS[:PORT], e.g. 192.168.1.255:14650");
            }
        }
        if (port < 1 || port > 65535) {
            throw new IllegalArgumentException("--broadcast '" + text + "': port must be "
                    + "1..65535");
        }
        InetAddress address;
        try {
            address = InetAddress.getByName(host);
        } catch (UnknownHostException e) {
            throw new IllegalArgumentException("--broadcast '" + text + "': unknown address '"
                    + host + "'; expected ADDRESS[:PORT], e.g. 192.168.1.255:14650");
        }
        if (!(address instanceof Inet4Address)) {
            throw new IllegalArgumentException("--broadcast '" + text + "': broadcast needs an "
                    + "IPv4 address");
        }
        return new BeaconTarget(address, port);
    }

    /**
     * Returns the broadcast address of interface {@code name} (for example wlan0 on the
     * ad-hoc network) on the reference's port.
     *
     * @throws IllegalArgumentException naming the option when the interface is missing, down
     *     or has no IPv4 broadcast address
     */
    public static BeaconTarget ofInterface(String name) {
        NetworkInterface nic;
        try {
            nic = NetworkInterface.getByName(name);
            if (nic == null) {
                throw new IllegalArgumentException("--iface " + name + ": no such network "
                        + "interface (see `ip link`)");
            }
            if (!nic.isUp()) {
                throw new IllegalArgumentException("--iface " + name + ": the interface is down");
            }
        } catch (SocketException e) {
            throw new IllegalArgumentException("--iface " + name + ": " + e.getMessage());
        }
        for (InterfaceAddress a : nic.getInterfaceAddresses()) {
            if (a.getAddress() instanceof Inet4Address && a.getBroadcast() != null) {
                return new BeaconTarget(a.getBroadcast(), UdpBroadcastRadio.DEFAULT_PORT);
            }
        }
        throw new IllegalArgumentException("--iface " + name + ": no IPv4 address with a "
                + "broadcast address; use --broadcast ADDRESS:PORT");
    }

    @Override
    public String toString() {
        return broadcast.getHostAddress() + ":" + port;
    }
}
