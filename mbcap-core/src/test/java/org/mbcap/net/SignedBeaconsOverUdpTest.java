package org.mbcap.net;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.BeaconKey;
import org.mbcap.beacon.BeaconSecurity;
import org.mbcap.beacon.BeaconSigner;
import org.mbcap.beacon.BeaconTable;
import org.mbcap.beacon.PointEncoding;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.beacon.RejectReason;
import org.mbcap.geo.UtmPoint;
import org.mbcap.runtime.Listener;

/**
 * Signed beacons over real UDP sockets on loopback (issue 7): a receiver that requires
 * authentication stores the fleet member's beacon, and ignores, counting each, a stranger's
 * unsigned beacon claiming the highest id and a replay of a captured signed datagram.
 */
class SignedBeaconsOverUdpTest {

    private static final BeaconCodec CODEC = new BeaconCodec(PointEncoding.DOUBLE);

    private static Beacon beacon(long id) {
        return new Beacon(id, 1, ProtocolState.NORMAL, false, Beacon.NO_UAV, 10f, 9.5f, 0,
                List.of(new UtmPoint(725_000, 4_372_000, 30)));
    }

    @Test
    void aRequiringReceiverIgnoresForgedAndReplayedBeacons() throws Exception {
        BeaconKey key = BeaconKey.derive(1, "fleet secret of thirty-two bytes".getBytes());
        int port = UdpBroadcastRadioTest.freePort();
        try (UdpBroadcastRadio member = UdpBroadcastRadio.open(
                UdpBroadcastRadioTest.loopbackBroadcast(), port);
                UdpBroadcastRadio stranger = UdpBroadcastRadio.open(
                        UdpBroadcastRadioTest.loopbackBroadcast(), port);
                UdpBroadcastRadio receiver = UdpBroadcastRadio.open(
                        UdpBroadcastRadioTest.loopbackBroadcast(), port)) {
            BeaconTable table = new BeaconTable(2, 10_000_000_000L);
            Listener listener = new Listener(CODEC, table, BeaconSecurity.signed(key, true, 1)
                    .verifier(CODEC).orElseThrow());
            byte[] buf = new byte[BeaconCodec.MAX_DATAGRAM_BYTES];
            CODEC.encode(beacon(5), buf);
            byte[] signed = Arrays.copyOf(buf, new BeaconSigner(key, CODEC, 1).sign(buf));
            byte[] forged = CODEC.encode(beacon(Long.MAX_VALUE));
            member.broadcast(signed, 0, signed.length);
            stranger.broadcast(forged, 0, forged.length);
            stranger.broadcast(signed, 0, signed.length);  // captured and sent again

            byte[] in = new byte[BeaconCodec.MAX_DATAGRAM_BYTES];
            for (int i = 0; i < 3; i++) {
                listener.onDatagram(in, 0, receiver.receive(in), i);
            }
            assertThat(table.latest(5)).isPresent();
            assertThat(table.latest(Long.MAX_VALUE)).isEmpty();
            Listener.Stats s = listener.stats();
            assertThat(s.stored()).isEqualTo(1);
            assertThat(s.rejected().get(RejectReason.UNSIGNED)).isEqualTo(1);
            assertThat(s.rejected().get(RejectReason.REPLAYED)).isEqualTo(1);
        }
    }
}
