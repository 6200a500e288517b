package org.mbcap.uav.mavlink;

import java.io.IOException;

/** Opens the transport a {@link LinkSpec} names. */
final class Transports {

    private Transports() {
    }

    /** Opens {@code spec}; the IOException's message says what failed, in one line. */
    static Transport open(LinkSpec spec) throws IOException {
        if (spec instanceof LinkSpec.Serial s) {
            return SerialTransport.open(s);
        }
        if (spec instanceof LinkSpec.Tcp t) {
            return TcpTransport.open(t);
        }
        if (spec instanceof LinkSpec.Udp u) {
            return UdpTransport.open(u);
        }
        return UdpTransport.open((LinkSpec.UdpIn) spec);
    }
}
