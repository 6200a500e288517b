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
import org.mbcap.geo.UtmPoint;
import org.mbcap.protocol.ProtocolActivity;

/** The status table: one row a UAV, the protocol state and whom it avoids, stale rows marked. */
class StatusTableTest {

    private static StatusReport status(ProtocolActivity activity, ProtocolState state,
            long avoiding, FlightMode mode) {
        return new StatusReport(NodeState.FLYING, Optional.of(new ProtocolView(activity, state,
                avoiding, 2)), mode, true, Optional.of(new UtmPoint(728200.25, 4373694.5, 10)),
                4.5, OptionalDouble.of(0.8), 2, 1, 0, "0.1.0", "MBCAP-e");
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
        assertThat(lines[0]).startsWith("ID").contains("PROTOCOL").contains("AGE");
        assertThat(lines[1]).startsWith("1 ").contains("Go on, please <-> 3").contains("GUIDED")
                .contains("0.2s").doesNotContain("STALE");
        assertThat(lines[2]).startsWith("2 ").contains("STOPPED (Normal)").contains("LOITER")
                .contains("4.0s STALE");
        assertThat(lines[3]).startsWith("3 ").contains("Overtaking <-> 1").contains("80%")
                .doesNotContain("STALE");
        assertThat(lines[4]).startsWith("4 ").contains("Normal [HOLD]").contains("STALE");

        JsonNode json = StatusTable.json(view.rows(), now);
        assertThat(json).hasSize(4);
        assertThat(json.get(1).get("stale").asBoolean()).isTrue();
        assertThat(json.get(0).get("stale").asBoolean()).isFalse();
        assertThat(json.get(2).get("protocolState").asText()).isEqualTo("OVERTAKING");
        assertThat(json.get(2).get("idAvoiding").asLong()).isEqualTo(1);
    }
}
