package org.mbcap.beacon;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.mbcap.geo.UtmPoint;

class BeaconTableTest {

    private static final long SECOND = 1_000_000_000L;
    private static final long OWN = 5;

    private final BeaconTable table = new BeaconTable(OWN, 10 * SECOND);

    private static Beacon beacon(long id, long age, UtmPoint... pts) {
        return new Beacon(id, 0, ProtocolState.NORMAL, false, Beacon.NO_UAV, 10f, 10f, age,
                List.of(pts));
    }

    private static final UtmPoint A = new UtmPoint(1, 2, 3);
    private static final UtmPoint B = new UtmPoint(4, 5, 6);

    /**
     * Attack 1 of issue 23: unsigned beacons under fresh ids (accepted with --insecure) grew
     * the table until the heap ran out. Now a new sender beyond the bound is dropped and a
     * neighbour held already keeps its place and its updates.
     */
    @Test
    void aFloodUnderFreshIdsNeitherGrowsTheTableNorPushesOutANeighbour() {
        BeaconTable bounded = new BeaconTable(OWN, 10 * SECOND, 64);
        assertThat(bounded.offer(beacon(1, 0, A), SECOND)).isEqualTo(BeaconTable.Offer.STORED);
        int full = 0;
        for (long id = 1_000; id < 101_000; id++) {
            if (bounded.offer(beacon(id, 0, B), SECOND) == BeaconTable.Offer.FULL) {
                full++;
            }
        }
        assertThat(bounded.size()).isEqualTo(64);
        assertThat(full).isEqualTo(100_000 - 63);
        assertThat(bounded.offer(beacon(1, 0, B), 2 * SECOND))
                .isEqualTo(BeaconTable.Offer.STORED);
        assertThat(bounded.latest(1).orElseThrow().beacon().points()).containsExactly(B);
        // Once the forged ones expire, room comes back for a new neighbour.
        bounded.purge(11_500_000_000L);
        assertThat(bounded.offer(beacon(2, 0, A), 11_500_000_000L))
                .isEqualTo(BeaconTable.Offer.STORED);
        assertThat(new BeaconTable(OWN, SECOND).maxSenders())
                .isEqualTo(BeaconTable.DEFAULT_MAX_SENDERS);
    }

    @Test
    void aSharedHeardBeaconIsStoredItselfAndJudgedLikeItsBeacon() {
        HeardBeacon shared = HeardBeacon.received(beacon(1, 300_000_000L, A), 2 * SECOND);
        BeaconTable other = new BeaconTable(OWN + 1, 10 * SECOND);
        assertThat(table.offer(shared)).isEqualTo(BeaconTable.Offer.STORED);
        assertThat(other.offer(shared)).isEqualTo(BeaconTable.Offer.STORED);
        assertThat(table.latest(1).orElseThrow()).isSameAs(shared);
        assertThat(other.latest(1).orElseThrow()).isSameAs(shared);
        // Older data than the stored one is outdated, as through offer(Beacon, long).
        HeardBeacon older = HeardBeacon.received(beacon(1, 1_500_000_000L, B), 2_100_000_000L);
        assertThat(table.offer(older)).isEqualTo(BeaconTable.Offer.OUTDATED);
        assertThat(table.offer(HeardBeacon.received(beacon(OWN, 0, A), 0)))
                .isEqualTo(BeaconTable.Offer.OWN);
        assertThat(table.offer(HeardBeacon.received(beacon(2, 0), 0)))
                .isEqualTo(BeaconTable.Offer.EMPTY);
        assertThat(table.latest(1).orElseThrow()).isSameAs(shared);
        assertThat(table.size()).isEqualTo(1);
    }

    @Test
    void dropsItsOwnBeacon() {
        assertThat(table.offer(beacon(OWN, 0, A), 0)).isEqualTo(BeaconTable.Offer.OWN);
        assertThat(table.size()).isZero();
    }

    @Test
    void dropsBeaconsWithoutPoints() {
        assertThat(table.offer(beacon(1, 0), 0)).isEqualTo(BeaconTable.Offer.EMPTY);
        assertThat(table.latest(1)).isEmpty();
    }

    @Test
    void keepsTheNewestBeaconPerSender() {
        table.offer(beacon(1, 0, A), SECOND);
        table.offer(beacon(1, 0, B), 2 * SECOND);
        assertThat(table.latest(1)).hasValueSatisfying(h -> {
            assertThat(h.beacon().points()).containsExactly(B);
            assertThat(h.receivedAtNanos()).isEqualTo(2 * SECOND);
        });
        assertThat(table.size()).isEqualTo(1);
    }

    @Test
    void aLateDatagramWithOlderDataDoesNotReplaceNewerData() {
        table.offer(beacon(1, 0, B), 2 * SECOND);
        // Arrives later, but its data was captured 1.5 s before it was sent: older.
        BeaconTable.Offer result = table.offer(beacon(1, 1_500_000_000L, A), 2_100_000_000L);
        assertThat(result).isEqualTo(BeaconTable.Offer.OUTDATED);
        assertThat(table.latest(1).orElseThrow().beacon().points()).containsExactly(B);
    }

    @Test
    void aResendDelayedByJitterStillUpdatesTheStateFields() {
        table.offer(beacon(1, 0, A), 2 * SECOND);
        Beacon resend = new Beacon(1, 0, ProtocolState.STAND_STILL, true, 5, 10f, 0f,
                200_000_000L, List.of(A));
        // Same data, 30 ms less delay than the first: its data time looks 30 ms older.
        assertThat(table.offer(resend, 2_170_000_000L)).isEqualTo(BeaconTable.Offer.STORED);
        assertThat(table.latest(1).orElseThrow().beacon().landing()).isTrue();
    }

    @Test
    void dataTimeIsReceiveTimeMinusAge() {
        table.offer(beacon(1, 300_000_000L, A), 5 * SECOND);
        assertThat(table.latest(1).orElseThrow().dataTimeNanos())
                .isEqualTo(5 * SECOND - 300_000_000L);
    }

    @Test
    void beaconsExpireTenSecondsAfterTheirDataWasCaptured() {
        table.offer(beacon(1, SECOND, A), 2 * SECOND);   // data time 1 s
        table.offer(beacon(2, 0, A), 5 * SECOND);        // data time 5 s
        assertThat(table.fresh(11 * SECOND)).extracting(HeardBeacon::senderId)
                .containsExactly(2L, 1L);
        assertThat(table.fresh(11 * SECOND + 1)).extracting(HeardBeacon::senderId)
                .containsExactly(2L);
        assertThat(table.all()).hasSize(2);
        assertThat(table.purge(11 * SECOND + 1)).isEqualTo(1);
        assertThat(table.all()).extracting(HeardBeacon::senderId).containsExactly(2L);
    }

    @Test
    void freshListsTheHighestIdFirst() {
        table.offer(beacon(3, 0, A), SECOND);
        table.offer(beacon(9, 0, A), SECOND);
        table.offer(beacon(1, 0, A), SECOND);
        assertThat(table.fresh(SECOND)).extracting(HeardBeacon::senderId)
                .containsExactly(9L, 3L, 1L);
    }
}
