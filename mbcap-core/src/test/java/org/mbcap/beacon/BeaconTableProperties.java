package org.mbcap.beacon;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.LongRange;
import net.jqwik.api.constraints.Size;
import org.mbcap.geo.UtmPoint;

/** The open-addressing table behaves like a plain map of the newest beacon per sender. */
class BeaconTableProperties {

    private static final long SECOND = 1_000_000_000L;

    record Step(long sender, int ageMillis, int advanceMillis, boolean purge) {
    }

    @Property(tries = 300)
    void behavesLikeAMapOfTheNewestDataPerSender(
            @ForAll @Size(max = 300) List<@IntRange(min = 0, max = 60) Integer> senders,
            @ForAll @Size(max = 300) List<@IntRange(min = 0, max = 3000) Integer> ages,
            @ForAll @LongRange(min = 0, max = 5) long own) {
        BeaconTable table = new BeaconTable(own, 10 * SECOND);
        Map<Long, Long> model = new HashMap<>();  // sender -> data time kept
        long now = 100 * SECOND;
        for (int k = 0; k < senders.size(); k++) {
            long id = senders.get(k) * 0x9E37L;  // sparse ids, some colliding in the slots
            long age = (ages.isEmpty() ? 0 : ages.get(k % ages.size())) * 1_000_000L;
            now += 150_000_000L;
            Beacon b = new Beacon(id, 0, ProtocolState.NORMAL, false, Beacon.NO_UAV, 5f, 5f,
                    age, List.of(new UtmPoint(k, 0, 0)));
            BeaconTable.Offer got = table.offer(b, now);
            long dataTime = now - age;
            BeaconTable.Offer want;
            if (id == own) {
                want = BeaconTable.Offer.OWN;
            } else if (model.containsKey(id) && dataTime < model.get(id)
                    - BeaconTable.REORDER_TOLERANCE_NANOS) {
                want = BeaconTable.Offer.OUTDATED;
            } else {
                want = BeaconTable.Offer.STORED;
                model.put(id, dataTime);
            }
            assertThat(got).isEqualTo(want);
            if (k % 37 == 36) {
                long t = now;
                int removed = table.purge(now);
                int before = model.size();
                model.values().removeIf(d -> t - d > 10 * SECOND);
                assertThat(removed).isEqualTo(before - model.size());
            }
        }
        assertThat(table.size()).isEqualTo(model.size());
        for (Map.Entry<Long, Long> e : model.entrySet()) {
            assertThat(table.latest(e.getKey())).hasValueSatisfying(
                    h -> assertThat(h.dataTimeNanos()).isEqualTo(e.getValue()));
        }
        long t = now;
        List<Long> fresh = new ArrayList<>();
        model.forEach((id, d) -> {
            if (t - d <= 10 * SECOND) {
                fresh.add(id);
            }
        });
        fresh.sort(Comparator.reverseOrder());
        assertThat(table.fresh(now)).extracting(HeardBeacon::senderId).isEqualTo(fresh);
    }

    /**
     * Purges mark slots removed in place and offers reuse them: with senders coming and going,
     * every lookup still finds exactly the senders the model holds, after every step.
     */
    @Property(tries = 300)
    void removedSlotsNeitherHideNorBringBackSenders(
            @ForAll @Size(min = 1, max = 400) List<@IntRange(min = 0, max = 40) Integer> senders,
            @ForAll @Size(min = 1, max = 400) List<@IntRange(min = 0, max = 4000) Integer> gaps,
            @ForAll @Size(min = 1, max = 400) List<Boolean> purges) {
        BeaconTable table = new BeaconTable(-7, 10 * SECOND);
        Map<Long, Long> model = new HashMap<>();
        long now = 0;
        for (int k = 0; k < senders.size(); k++) {
            long id = senders.get(k) * 0x9E37L;
            now += gaps.get(k % gaps.size()) * 1_000_000L;
            Beacon b = new Beacon(id, 0, ProtocolState.NORMAL, false, Beacon.NO_UAV, 5f, 5f, 0,
                    List.of(new UtmPoint(k, 0, 0)));
            assertThat(table.offer(b, now)).isEqualTo(BeaconTable.Offer.STORED);
            model.put(id, now);
            if (purges.get(k % purges.size())) {
                long t = now;
                int before = model.size();
                model.values().removeIf(d -> t - d > 10 * SECOND);
                assertThat(table.purge(now)).isEqualTo(before - model.size());
            }
            assertThat(table.size()).isEqualTo(model.size());
            for (long s = 0; s <= 40; s++) {
                long sid = s * 0x9E37L;
                Long want = model.get(sid);
                if (want == null) {
                    assertThat(table.latest(sid)).as("sender %d", s).isEmpty();
                } else {
                    assertThat(table.latest(sid)).as("sender %d", s).hasValueSatisfying(
                            h -> assertThat(h.dataTimeNanos()).isEqualTo(want));
                }
            }
            assertThat(table.all()).extracting(HeardBeacon::senderId)
                    .containsExactlyInAnyOrderElementsOf(model.keySet());
        }
    }
}
