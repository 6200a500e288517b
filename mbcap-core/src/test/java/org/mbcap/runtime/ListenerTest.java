package org.mbcap.runtime;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.BeaconTable;
import org.mbcap.beacon.DecodeResult;
import org.mbcap.beacon.HeardBeacon;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.UtmPoint;
import org.mbcap.protocol.MbcapParams;

class ListenerTest {

    private static final long SECOND = 1_000_000_000L;
    private static final BeaconCodec CODEC =
            new BeaconCodec(MbcapParams.MBCAP_E.pointEncoding());

    private static Beacon beacon(long id, long age, UtmPoint... pts) {
        return new Beacon(id, 0, ProtocolState.NORMAL, false, Beacon.NO_UAV, 10f, 10f, age,
                List.of(pts));
    }

    /** The same datagrams through onDecoded and through onHeard: same counts, same table. */
    @Test
    void aDatedBeaconCountsAndPurgesLikeItsDecodedDatagram() {
        UtmPoint p = new UtmPoint(1, 2, 3);
        Beacon[] beacons = {beacon(2, 0, p), beacon(2, 1_500_000_000L, p), beacon(7, 0, p),
            beacon(3, 0), beacon(4, 0, p)};
        long[] at = {SECOND, 2 * SECOND, 3 * SECOND, 4 * SECOND, 20 * SECOND};
        BeaconTable decodedTable = new BeaconTable(7, 10 * SECOND);
        BeaconTable heardTable = new BeaconTable(7, 10 * SECOND);
        Listener decoded = new Listener(CODEC, decodedTable);
        Listener heard = new Listener(CODEC, heardTable);
        for (int k = 0; k < beacons.length; k++) {
            decoded.onDecoded(new DecodeResult.Decoded(beacons[k]), at[k]);
            heard.onHeard(HeardBeacon.received(beacons[k], at[k]));
        }
        Listener.Stats s = heard.stats();
        assertThat(s).isEqualTo(decoded.stats());
        assertThat(s.datagrams()).isEqualTo(5);
        assertThat(s.stored()).isEqualTo(2);
        assertThat(s.outdated()).isEqualTo(1);
        assertThat(s.own()).isEqualTo(1);
        assertThat(s.empty()).isEqualTo(1);
        // The purge at 20 s forgot sender 2 in both.
        assertThat(heardTable.all()).isEqualTo(decodedTable.all());
        assertThat(heardTable.all()).extracting(HeardBeacon::senderId).containsExactly(4L);
    }
}
