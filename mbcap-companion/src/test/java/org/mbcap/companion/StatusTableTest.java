package org.mbcap.companion;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import java.net.InetAddress;
import java.util.Optional;
import java.util.OptionalDouble;
import org.junit.jupiter.api.Test;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.control.NodeState;
import org.mbcap.control.ProtocolView;
import org.mbcap.control.StatusReport;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.GeoPoint;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.protocol.ProtocolActivity;

/** The status table: one row a UAV, the protocol state and whom it avoids, stale rows marked. */
class StatusTableTest {

    private static StatusReport status(ProtocolActivity activity, ProtocolState state,
            long avoiding, FlightMode mode) {
        return new StatusReport(NodeState.FLYING, Optional.of(new ProtocolView(activity, state,
                avoiding, 2)), mode, true, Optional.of(new UtmPoint(728200.25, 4373694.5, 10)),
                Optional.of(UtmProjection.of(30, true)), 4.5, OptionalDouble.of(0.8), 2, 1, 0,
                "0.1.0", "MBCAP-e", false);
    }

    @Test
    void rowsShowProtocolStatesAndMarkSilentUavsStale() throws Exception {
        long now = 100_000_000_000L;
        FleetView view = new FleetView();
        InetAddress from = InetAddress.getLoopbackAddress();
        view.heard(3, status(ProtocolActivity.ACTIVE, ProtocolState.OVERTAKING, 1,
                FlightMode.AUTO), from, now - 500_000_000L);
        view.heard(1, status(ProtocolActivity.ACTIVE, ProtocolState.GO_ON_PLEASE, 3,
                FlightMode.GUIDED), from, now - 200_000_000L);
        view.heard(2, status(ProtocolActivity.STOPPED, ProtocolState.NORMAL, -1,
                FlightMode.LOITER), from, now - 4_000_000_000L);
        view.heard(4, status(ProtocolActivity.PAUSED, ProtocolState.NORMAL, -1,
                FlightMode.BRAKE), from, now - 3_100_000_000L);
        String table = StatusTable.status(view.rows(), now);
        String[] lines = table.split("\n");
        assertThat(lines).hasSize(5);
        assertThat(lines[0]).startsWith("ID").contains("PROTOCOL").contains("LAT")
                .contains("LON").contains("AGE");
        assertThat(lines[1]).startsWith("1 ").contains("Go on please>3").contains("GUIDED")
                .endsWith(" 0.2").doesNotContain("STALE");
        assertThat(lines[2]).startsWith("2 ").contains("STALE").contains("STOPPED")
                .contains("LOITER").endsWith(" 4.0");
        assertThat(lines[3]).startsWith("3 ").contains("flying").contains("Overtaking>1")
                .contains("80%").doesNotContain("STALE");
        assertThat(lines[4]).startsWith("4 ").contains("HOLD Normal").contains("STALE");
        // The position a pilot reads: latitude and longitude (Valencia), not UTM metres.
        GeoPoint at = UtmProjection.of(30, true).toGeo(new UtmPoint(728200.25, 4373694.5, 0));
        assertThat(lines[1]).contains(String.format(java.util.Locale.ROOT, "%.5f %10.5f",
                at.latitudeDeg(), at.longitudeDeg())).doesNotContain("728200");
        // Columns line up, and the table fits an 80-column terminal.
        for (String line : lines) {
            assertThat(line.length()).as(line).isLessThanOrEqualTo(80);
        }
        assertThat(lines[1].indexOf("GUIDED")).isEqualTo(lines[0].indexOf("MODE"));
        assertThat(lines[2].indexOf("LOITER")).isEqualTo(lines[0].indexOf("MODE"));

        JsonNode json = StatusTable.json(view.rows(), now);
        assertThat(json).hasSize(4);
        assertThat(json.get(1).get("stale").asBoolean()).isTrue();
        assertThat(json.get(0).get("stale").asBoolean()).isFalse();
        assertThat(json.get(2).get("protocolState").asText()).isEqualTo("OVERTAKING");
        assertThat(json.get(2).get("idAvoiding").asLong()).isEqualTo(1);
        assertThat(json.get(0).get("position").get("lat").asDouble())
                .isEqualTo(at.latitudeDeg());
        assertThat(json.get(0).get("utm").get("zone").asText()).isEqualTo("30N");
        assertThat(json.get(0).get("utm").get("easting").asDouble()).isEqualTo(728200.25);
    }

    /** A disarmed STABILIZE, the longest mode, no longer pushes the columns right. */
    @Test
    void aDisarmedModeIsLowerCaseAndKeepsTheColumns() throws Exception {
        long now = 100_000_000_000L;
        FleetView view = new FleetView();
        InetAddress from = InetAddress.getLoopbackAddress();
        StatusReport s = status(ProtocolActivity.ACTIVE, ProtocolState.MOVING_ASIDE, 12,
                FlightMode.STABILIZE);
        view.heard(1, new StatusReport(NodeState.CONFIGURING, s.protocol(), s.mode(), false,
                s.position(), s.plane(), 0, OptionalDouble.empty(), 0, 0, 0, "0.1.0", "MBCAP-e",
                false), from, now);
        view.heard(2, status(ProtocolActivity.ACTIVE, ProtocolState.NORMAL, -1,
                FlightMode.AUTO), from, now);
        String[] lines = StatusTable.status(view.rows(), now).split("\n");
        assertThat(lines[1]).contains(" setup ").contains("Moving aside>12").contains("stabilize");
        assertThat(lines[1].indexOf("stabilize")).isEqualTo(lines[0].indexOf("MODE"));
        assertThat(lines[1].length()).isEqualTo(lines[2].length()).isLessThanOrEqualTo(80);
    }
}
