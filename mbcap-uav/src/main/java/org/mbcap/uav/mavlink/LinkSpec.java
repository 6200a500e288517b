package org.mbcap.uav.mavlink;

/**
 * Where the flight controller is: a serial port, a TCP server (a SITL or a telemetry bridge),
 * a UDP peer we send to, or a UDP port we listen on. Written as the {@code --fc} strings
 * {@code serial:/dev/ttyAMA0:921600}, {@code tcp:HOST:PORT}, {@code udp:HOST:PORT} and
 * {@code udpin:PORT}; {@link LinkSpecParser} reads them.
 */
public sealed interface LinkSpec {

    /** Returns the spec as it is written on the command line. */
    String text();

    /**
     * Tells whether the link should be closed and opened again after a silence: a TCP
     * connection whose peer vanished without a FIN stays "open" for many minutes.
     */
    default boolean reopenWhenSilent() {
        return false;
    }

    /**
     * A serial port, read with jSerialComm (mavlink-notes §5).
     *
     * @param device the device path, for example {@code /dev/ttyAMA0} or a pty link
     * @param baud the baud rate, for example 921600 (ArduPilot SERIALn_BAUD 921)
     */
    record Serial(String device, int baud) implements LinkSpec {
        /** Checks the values. */
        public Serial {
            if (device == null || device.isBlank()) {
                throw new IllegalArgumentException("serial device must not be empty");
            }
            if (baud <= 0) {
                throw new IllegalArgumentException("baud rate must be > 0: " + baud);
            }
        }

        @Override
        public String text() {
            return "serial:" + device + ":" + baud;
        }
    }

    /** A TCP server we connect to, as SITL serves its SERIAL0 on port 5760 (notes §2.2). */
    record Tcp(String host, int port) implements LinkSpec {
        /** Checks the values. */
        public Tcp {
            LinkSpecParser.checkHostAndPort(host, port);
        }

        @Override
        public String text() {
            return "tcp:" + host + ":" + port;
        }

        @Override
        public boolean reopenWhenSilent() {
            return true;
        }
    }

    /** A UDP peer we send to, from an ephemeral port; we read whatever comes back. */
    record Udp(String host, int port) implements LinkSpec {
        /** Checks the values. */
        public Udp {
            LinkSpecParser.checkHostAndPort(host, port);
        }

        @Override
        public String text() {
            return "udp:" + host + ":" + port;
        }
    }

    /**
     * A UDP port we listen on; replies go to the flight controller, the first peer heard (as
     * SITL's UDP server serves one client) or the one given, and datagrams from anyone else
     * are dropped (issue 23: it answered whoever sent last, from anywhere).
     *
     * @param bindHost the local address to bind, {@code 0.0.0.0} for every interface
     * @param port the local port, 0 for any free one
     * @param peerHost the only host heard, or empty for the first one that sends
     * @param peerPort the only port heard on it, or 0 for any
     */
    record UdpIn(String bindHost, int port, String peerHost, int peerPort) implements LinkSpec {
        /** Every interface. */
        public static final String ANY = "0.0.0.0";

        /** Listens on {@code bindHost:port}, locked to the first peer heard. */
        public UdpIn(String bindHost, int port) {
            this(bindHost, port, "", 0);
        }

        /** Checks the values. */
        public UdpIn {
            if (bindHost == null || bindHost.isBlank()) {
                throw new IllegalArgumentException("bind address must not be empty");
            }
            if (port < 0 || port > 65535) {
                throw new IllegalArgumentException("port must be 0..65535: " + port);
            }
            if (peerHost == null || (peerHost.isEmpty() && peerPort != 0)) {
                throw new IllegalArgumentException("a peer port needs a peer host");
            }
            if (peerPort < 0 || peerPort > 65535) {
                throw new IllegalArgumentException("peer port must be 0..65535: " + peerPort);
            }
        }

        @Override
        public String text() {
            return "udpin:" + (ANY.equals(bindHost) ? "" : bindHost + ":") + port
                    + (peerHost.isEmpty() ? "" : "@" + peerHost + (peerPort == 0 ? ""
                            : ":" + peerPort));
        }
    }
}
