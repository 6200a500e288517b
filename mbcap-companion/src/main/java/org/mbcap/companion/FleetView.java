package org.mbcap.companion;

import java.net.InetAddress;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.mbcap.control.StatusReport;

/**
 * The UAVs the companion has heard, each with its last status, where it came from and when:
 * what discover and status print. A UAV silent for {@link #STALE_AFTER_NANOS} is stale.
 */
final class FleetView {

    /** A UAV is stale when its last status is older than this: three missed 1 Hz reports. */
    static final long STALE_AFTER_NANOS = 3_000_000_000L;

    /** One UAV's last status. */
    record Row(long id, StatusReport status, InetAddress from, long atNanos, long reports) {

        /** Returns the age of the status at {@code now} [s]. */
        double ageSeconds(long now) {
            return (now - atNanos) / 1e9;
        }

        /** Tells whether the status is stale at {@code now}. */
        boolean stale(long now) {
            return now - atNanos > STALE_AFTER_NANOS;
        }
    }

    private final Map<Long, Row> rows = new TreeMap<>();

    /** Records a status from UAV {@code id}. */
    void heard(long id, StatusReport status, InetAddress from, long atNanos) {
        Row old = rows.get(id);
        rows.put(id, new Row(id, status, from, atNanos, old == null ? 1 : old.reports() + 1));
    }

    /** Returns the rows by UAV id. */
    List<Row> rows() {
        return new ArrayList<>(rows.values());
    }

    /** Returns the ids heard. */
    List<Long> ids() {
        return new ArrayList<>(rows.keySet());
    }

    /** Tells whether nobody was heard. */
    boolean isEmpty() {
        return rows.isEmpty();
    }
}
