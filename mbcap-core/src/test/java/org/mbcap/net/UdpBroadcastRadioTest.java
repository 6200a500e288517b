package org.mbcap.net;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.BeaconTable;
import org.mbcap.beacon.PointEncoding;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.UtmPoint;
import org.mbcap.runtime.Listener;

/** Real UDP broadcast on the loopback network (127.255.255.255), real sockets. */
class UdpBroadcastRadioTest {

    private static final BeaconCodec CODEC = new BeaconCodec(PointEncoding.DOUBLE);

    static int freePort() throws IOException {
        try (DatagramSocket s = new DatagramSocket(0)) {
            return s.getLocalPort();
        }
    }

    static InetAddress loopbackBroadcast() throws IOException {
        return InetAddress.getByName("127.255.255.255");
    }

    private static Beacon beacon(long id) {
        return new Beacon(id, 1, ProtocolState.NORMAL, false, Beacon.NO_UAV, 10f, 9.5f, 0,
                List.of(new UtmPoint(725_000, 4_372_000, 30), new UtmPoint(725_005, 4_372_000,
                        30)));
    }

    @Test
    void twoRadiosOnOnePortExchangeRealBeacons() throws Exception {
        int port = freePort();
        try (UdpBroadcastRadio a = UdpBroadcastRadio.open(loopbackBroadcast(), port);
                UdpBroadcastRadio b = UdpBroadcastRadio.open(loopbackBroadcast(), port)) {
            BeaconTable tableA = new BeaconTable(1, 10_000_000_000L);
            BeaconTable tableB = new BeaconTable(2, 10_000_000_000L);
            Listener listenerA = new Listener(CODEC, tableA);
            Listener listenerB = new Listener(CODEC, tableB);

            byte[] fromA = CODEC.encode(beacon(1));
            byte[] fromB = CODEC.encode(beacon(2));
            a.broadcast(fromA, 0, fromA.length);
            b.broadcast(fromB, 0, fromB.length);

            byte[] buf = new byte[BeaconCodec.MAX_DATAGRAM_BYTES];
            // Each socket hears both broadcasts, its own included (reference §2.3).
            for (int i = 0; i < 2; i++) {
                listenerA.onDatagram(buf, 0, a.receive(buf), 0);
                listenerB.onDatagram(buf, 0, b.receive(buf), 0);
            }
            assertThat(tableA.latest(2)).hasValueSatisfying(
                    h -> assertThat(h.beacon()).isEqualTo(beacon(2)));
            assertThat(tableB.latest(1)).hasValueSatisfying(
                    h -> assertThat(h.beacon()).isEqualTo(beacon(1)));
            assertThat(listenerA.stats().own()).isEqualTo(1);
            assertThat(listenerB.stats().own()).isEqualTo(1);
            assertThat(tableA.size()).isEqualTo(1);
            assertThat(a.sentCount()).isEqualTo(1);
            assertThat(a.receivedCount()).isEqualTo(2);
        }
    }

    @Test
    void garbageOnTheBeaconPortIsCountedNotFatal() throws Exception {
        int port = freePort();
        try (UdpBroadcastRadio a = UdpBroadcastRadio.open(loopbackBroadcast(), port);
                UdpBroadcastRadio b = UdpBroadcastRadio.open(loopbackBroadcast(), port)) {
            Listener listener = new Listener(CODEC, new BeaconTable(2, 10_000_000_000L));
            byte[] junk = "not a beacon".getBytes(java.nio.charset.StandardCharsets.US_ASCII);
            a.broadcast(junk, 0, junk.length);
            byte[] buf = new byte[BeaconCodec.MAX_DATAGRAM_BYTES];
            listener.onDatagram(buf, 0, b.receive(buf), 0);
            assertThat(listener.stats().rejectedTotal()).isEqualTo(1);
            assertThat(listener.stats().stored()).isZero();
        }
    }

    @Test
    void closingUnblocksAReceiver() throws Exception {
        UdpBroadcastRadio r = UdpBroadcastRadio.open(loopbackBroadcast(), freePort());
        Thread t = new Thread(() -> {
            try {
                r.receive(new byte[10]);
            } catch (IOException expected) {
                // closed: the listener thread ends here
            }
        });
        t.start();
        Thread.sleep(100);
        r.close();
        t.join(2000);
        assertThat(t.isAlive()).isFalse();
    }
}
