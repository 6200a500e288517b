package org.mbcap.uav.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.InputStream;
import java.io.OutputStream;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.SocketTimeoutException;
import org.junit.jupiter.api.Test;

/**
 * Issue 23, item 10: {@code --fc udpin} answered whoever sent last, from anywhere, so anyone
 * on the network could take the flight controller's place. It now locks to the first peer
 * heard (or the one given after @), drops what others send and answers only its peer. Real
 * UDP on loopback.
 */
class UdpTransportTest {

    private static final InetAddress LOOPBACK = InetAddress.getLoopbackAddress();

    @Test
    void aListeningLinkLocksToItsFirstPeerAndIgnoresTheOthers() throws Exception {
        try (UdpTransport t = UdpTransport.open(new LinkSpec.UdpIn("127.0.0.1", 0));
                DatagramSocket fc = new DatagramSocket(0, LOOPBACK);
                DatagramSocket intruder = new DatagramSocket(0, LOOPBACK)) {
            InetSocketAddress link = new InetSocketAddress(LOOPBACK, t.localPort());
            InputStream in = t.input();
            fc.send(new DatagramPacket(new byte[] {1, 2}, 2, link));
            assertThat(in.read()).isEqualTo(1);
            assertThat(in.read()).isEqualTo(2);
            intruder.send(new DatagramPacket(new byte[] {66}, 1, link));
            fc.send(new DatagramPacket(new byte[] {3}, 1, link));
            assertThat(in.read()).as("the intruder's byte is dropped").isEqualTo(3);
            assertThat(t.foreignDatagrams()).isEqualTo(1);

            OutputStream out = t.output();
            out.write(new byte[] {9, 9});
            out.flush();
            assertThat(receive(fc)).as("the reply goes to the flight controller").isEqualTo(2);
            assertThat(receive(intruder)).as("and never to the intruder").isEqualTo(-1);
        }
    }

    @Test
    void aGivenPeerIsTheOnlyOneHeard() throws Exception {
        try (DatagramSocket fc = new DatagramSocket(0, LOOPBACK);
                DatagramSocket first = new DatagramSocket(0, LOOPBACK);
                UdpTransport t = UdpTransport.open(new LinkSpec.UdpIn("127.0.0.1", 0,
                        "127.0.0.1", fc.getLocalPort()))) {
            InetSocketAddress link = new InetSocketAddress(LOOPBACK, t.localPort());
            first.send(new DatagramPacket(new byte[] {66}, 1, link));  // not the one given
            fc.send(new DatagramPacket(new byte[] {7}, 1, link));
            assertThat(t.input().read()).isEqualTo(7);
            assertThat(t.foreignDatagrams()).isEqualTo(1);
            assertThat(t.describe()).contains("from 127.0.0.1:" + fc.getLocalPort() + " only");
        }
    }

    /** Returns the length of the next datagram within 0.5 s, or -1. */
    private static int receive(DatagramSocket s) throws Exception {
        s.setSoTimeout(500);
        DatagramPacket p = new DatagramPacket(new byte[64], 64);
        try {
            s.receive(p);
            return p.getLength();
        } catch (SocketTimeoutException e) {
            return -1;
        }
    }
}
