package org.mbcap.uav.mavlink;

import java.util.Locale;

/**
 * Reads a {@code --fc} string into a {@link LinkSpec}. Every error is one line that quotes the
 * string and shows the accepted forms, so a typo on a field laptop is fixed at once.
 */
public final class LinkSpecParser {

    /** The accepted forms, for error messages and help. */
    public static final String FORMS = "serial:DEVICE:BAUD (e.g. serial:/dev/ttyAMA0:921600), "
            + "tcp:HOST:PORT, udp:HOST:PORT or udpin:PORT[@PEER[:PEERPORT]]";

    private LinkSpecParser() {
    }

    /**
     * Parses {@code text}.
     *
     * @throws IllegalArgumentException with a one-line reason
     */
    public static LinkSpec parse(String text) {
        if (text == null || text.isBlank()) {
            throw new IllegalArgumentException("empty flight-controller link; expected " + FORMS);
        }
        String t = text.trim();
        int colon = t.indexOf(':');
        String kind = colon < 0 ? t : t.substring(0, colon).toLowerCase(Locale.ROOT);
        String rest = colon < 0 ? "" : t.substring(colon + 1);
        try {
            return switch (kind) {
                case "serial" -> serial(rest);
                case "tcp" -> new LinkSpec.Tcp(host(rest), port(rest));
                case "udp" -> new LinkSpec.Udp(host(rest), port(rest));
                case "udpin" -> udpIn(rest);
                default -> throw new IllegalArgumentException("unknown link type '" + kind + "'");
            };
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("cannot read flight-controller link '" + t + "': "
                    + e.getMessage() + "; expected " + FORMS, e);
        }
    }

    private static LinkSpec serial(String rest) {
        int last = rest.lastIndexOf(':');
        if (last <= 0 || last == rest.length() - 1) {
            throw new IllegalArgumentException("a serial link needs a device and a baud rate");
        }
        String device = rest.substring(0, last);
        String baudText = rest.substring(last + 1);
        int baud;
        try {
            baud = Integer.parseInt(baudText);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("baud rate '" + baudText + "' is not a number");
        }
        return new LinkSpec.Serial(device, baud);
    }

    private static String host(String rest) {
        int last = rest.lastIndexOf(':');
        if (last <= 0) {
            throw new IllegalArgumentException("needs HOST:PORT");
        }
        return rest.substring(0, last);
    }

    private static int port(String rest) {
        return portNumber(rest.substring(rest.lastIndexOf(':') + 1));
    }

    /**
     * Reads {@code udpin:14550} and, as pymavlink writes it, {@code udpin:0.0.0.0:14550}, with
     * an optional {@code @HOST} or {@code @HOST:PORT}: the only peer heard (else the first).
     */
    private static LinkSpec udpIn(String rest) {
        String peerHost = "";
        int peerPort = 0;
        int at = rest.indexOf('@');
        if (at >= 0) {
            String peer = rest.substring(at + 1);
            rest = rest.substring(0, at);
            int colon = peer.lastIndexOf(':');
            peerHost = colon < 0 ? peer : peer.substring(0, colon);
            peerPort = colon < 0 ? 0 : portNumber(peer.substring(colon + 1));
            if (peerHost.isBlank()) {
                throw new IllegalArgumentException("the peer after @ needs a host");
            }
        }
        int last = rest.lastIndexOf(':');
        if (last < 0) {
            return new LinkSpec.UdpIn(LinkSpec.UdpIn.ANY, portNumber(rest), peerHost, peerPort);
        }
        return new LinkSpec.UdpIn(rest.substring(0, last), portNumber(rest.substring(last + 1)),
                peerHost, peerPort);
    }

    private static int portNumber(String text) {
        int port;
        try {
            port = Integer.parseInt(text);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("port '" + text + "' is not a number");
        }
        if (port < 0 || port > 65535) {
            throw new IllegalArgumentException("port must be 0..65535: " + port);
        }
        return port;
    }

    static void checkHostAndPort(String host, int port) {
        if (host == null || host.isBlank()) {
            throw new IllegalArgumentException("host must not be empty");
        }
        if (port < 1 || port > 65535) {
            throw new IllegalArgumentException("port must be 1..65535: " + port);
        }
    }
}
