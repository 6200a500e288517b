package org.mbcap.uav;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetAddress;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.PointEncoding;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.UtmPoint;
import org.mbcap.net.UdpBroadcastRadio;
import org.mbcap.uav.peer.ScriptedVehicle;

/** Whom a UAV heard, counted on real UDP broadcast on loopback, as the jar counts it. */
class SenderCountsTest {

    private static final long OWN = 0x026d62000001L;

    @Test
    void countsDatagramsByTheSenderInTheirHeaderLeavingOutItsOwnAndRuntFrames()
            throws Exception {
        int port = ScriptedVehicle.freeUdpPort();
        InetAddress bcast = InetAddress.getByName("127.255.255.255");
        BeaconCodec codec = new BeaconCodec(PointEncoding.DOUBLE);
        try (UdpBroadcastRadio radio = UdpBroadcastRadio.open(bcast, port)) {
            SenderCounts counts = new SenderCounts(radio, OWN);
            long other = 0x026d62000003L;
            byte[] theirs = codec.encode(beacon(other));
            byte[] mine = codec.encode(beacon(OWN));
            byte[] big = codec.encode(beacon(Long.MAX_VALUE));
            List<byte[]> sent = List.of(theirs, mine, theirs, new byte[] {1, 2, 3}, big, theirs);
            for (byte[] d : sent) {
                radio.broadcast(d, 0, d.length);
            }
            byte[] buffer = new byte[BeaconCodec.MAX_DATAGRAM_BYTES];
            for (byte[] d : sent) {
                assertThat(counts.receive(buffer)).isEqualTo(d.length);
            }
            assertThat(counts.snapshot()).isEqualTo(Map.of(other, 3L, Long.MAX_VALUE, 1L));
        }
    }

    private static Beacon beacon(long id) {
        return new Beacon(id, 1, ProtocolState.NORMAL, false, Beacon.NO_UAV, 10f, 9.5f, 0,
                List.of(new UtmPoint(728_000, 4_373_000, 20)));
    }
}
