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

    /**
     * Attacks 1 and 8 of issue 23: rejected beacons were never reported in flight, and whom a
     * UAV heard was counted by whatever the first bytes claimed. Now every reason is reported,
     * the first at once and then at most once every ten seconds with its count, and only
     * accepted beacons are counted by sender, up to a bound.
     */
    @Test
    void refusalsAreReportedByReasonAtABoundedRateAndOnlyAcceptedSendersCounted() {
        BeaconTable table = new BeaconTable(7, 10 * SECOND);
        Listener listener = new Listener(CODEC, table);
        List<String> reports = new java.util.ArrayList<>();
        HeardSenders heard = new HeardSenders(3);
        listener.reportTo((now, reason, total, since, detail) -> reports.add(now / SECOND + " "
                + reason + " " + total + " " + since + " " + detail), heard);
        byte[] junk = {1, 2, 3, 4, 5, 6, 7, 8};
        for (int i = 0; i < 100_000; i++) {
            junk[0] = (byte) i;
            junk[1] = (byte) (i >> 8);
            listener.onDatagram(junk, 0, junk.length, i * 250_000L);  // 4000 a second, 25 s
        }
        assertThat(reports).containsExactly(
                "0 TOO_SHORT 1 1 8 bytes, header needs 40",
                "10 TOO_SHORT 40001 40000 8 bytes, header needs 40",
                "20 TOO_SHORT 80001 40000 8 bytes, header needs 40");
        assertThat(listener.stats().rejected().get(org.mbcap.beacon.RejectReason.TOO_SHORT))
                .isEqualTo(100_000);
        UtmPoint p = new UtmPoint(1, 2, 3);
        for (long id = 1; id <= 6; id++) {
            byte[] b = CODEC.encode(beacon(id, 0, p));
            listener.onDatagram(b, 0, b.length, 30 * SECOND);
            listener.onDatagram(b, 0, b.length, 30 * SECOND);
        }
        assertThat(heard.snapshot()).isEqualTo(java.util.Map.of(1L, 2L, 2L, 2L, 3L, 2L));
        assertThat(heard.gaps(1).orElseThrow().gaps()).isEqualTo(1);
        assertThat(heard.gaps(4)).isEmpty();
        assertThat(heard.others()).as("the beacons of senders 4-6, beyond the bound")
                .isEqualTo(6);
        byte[] own = CODEC.encode(beacon(7, 0, p));
        listener.onDatagram(own, 0, own.length, 30 * SECOND);
        assertThat(heard.others()).as("its own beacons are not counted").isEqualTo(6);
    }
}
