package org.mbcap.uav.mavlink.gcs;

import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.UnknownHostException;
import java.util.Locale;

/**
 * A ground station's UDP address, {@code udp:HOST:PORT} (MAVProxy's {@code --out} spelling;
 * {@code udpout:} is accepted too): where QGroundControl (UDP 14550 by default) or a MAVProxy
 * started with {@code --master=udp:HOST:PORT} listens.
 *
 * @param address the ground station's host and port
 */
public record GcsEndpoint(InetSocketAddress address) {

    /** QGroundControl's and MAVProxy's usual port. */
    public static final int DEFAULT_PORT = 14550;

    /**
     * Reads {@code udp:HOST:PORT}.
     *
     * @throws IllegalArgumentException with a one-line reason
     */
    public static GcsEndpoint parse(String text) {
        String t = text.trim();
        String lower = t.toLowerCase(Locale.ROOT);
        String rest;
        if (lower.startsWith("udp:")) {
            rest = t.substring(4);
        } else if (lower.startsWith("udpout:")) {
            rest = t.substring(7);
        } else {
            throw new IllegalArgumentException("--gcs " + text + ": expected udp:HOST:PORT, "
                    + "e.g. udp:127.0.0.1:" + DEFAULT_PORT);
        }
        int colon = rest.lastIndexOf(':');
        if (colon <= 0 || colon == rest.length() - 1) {
            throw new IllegalArgumentException("--gcs " + text + ": expected udp:HOST:PORT, "
                    + "e.g. udp:127.0.0.1:" + DEFAULT_PORT);
        }
        int port;
        try {
            port = Integer.parseInt(rest.substring(colon + 1));
        } catch (NumberFormatException e) {
            port = -1;
        }
        if (port < 1 || port > 65_535) {
            throw new IllegalArgumentException("--gcs " + text + ": the port must be 1-65535");
        }
        String host = rest.substring(0, colon);
        try {
            return new GcsEndpoint(new InetSocketAddress(InetAddress.getByName(host), port));
        } catch (UnknownHostException e) {
            throw new IllegalArgumentException("--gcs " + text + ": unknown host " + host);
        }
    }

    /** Returns {@code udp:HOST:PORT}. */
    public String text() {
        return "udp:" + address.getAddress().getHostAddress() + ":" + address.getPort();
    }
}
