package org.mbcap.log;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.UtmPoint;
import org.mbcap.protocol.ProtocolEvent;

class JsonlEventLogTest {

    private static final ObjectMapper JSON = new ObjectMapper();

    @Test
    void writesOneParseableObjectPerLine() throws Exception {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (JsonlEventLog log = new JsonlEventLog(bytes, 1_000_000_000L,
                JsonlEventLog.Flush.BUFFERED)) {
            log.onEvent(new ProtocolEvent.StateChanged(3_500_000_000L, 2, ProtocolState.NORMAL,
                    ProtocolState.STAND_STILL, 1, "stopped"));
            log.onEvent(new ProtocolEvent.RiskDetected(4_000_000_000L, 2, 1,
                    new UtmPoint(1, 2, 3)));
            log.onEvent(new ProtocolEvent.CommandIssued(4_250_000_000L, 2, "brake", true));
            log.record(5_000_000_000L, 2, "collision", "other", 1L, "distance", 3.5,
                    "hard", true);
        }
        List<String> lines = bytes.toString(StandardCharsets.UTF_8).lines().toList();
        assertThat(lines).hasSize(4);
        JsonNode state = JSON.readTree(lines.get(0));
        assertThat(state.get("t").asDouble()).isEqualTo(2.5);
        assertThat(state.get("uav").asLong()).isEqualTo(2);
        assertThat(state.get("event").asText()).isEqualTo("state");
        assertThat(state.get("to").asText()).isEqualTo("STAND_STILL");
        assertThat(state.get("other").asLong()).isEqualTo(1);
        assertThat(JSON.readTree(lines.get(1)).get("z").asDouble()).isEqualTo(3);
        assertThat(JSON.readTree(lines.get(2)).get("accepted").asBoolean()).isTrue();
        assertThat(JSON.readTree(lines.get(3)).get("distance").asDouble()).isEqualTo(3.5);
    }

    @Test
    void everyLineIsOnDiskBeforeTheCallReturns(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("events.jsonl");
        JsonlEventLog log = JsonlEventLog.create(file, 0, JsonlEventLog.Flush.EVERY_LINE);
        log.record(1_000_000, 7, "start");
        // Not closed: a killed process would leave exactly this.
        assertThat(Files.readAllLines(file)).hasSize(1).allSatisfy(l -> assertThat(
                JSON.readTree(l).get("event").asText()).isEqualTo("start"));
        log.close();
        log.record(2_000_000, 7, "after close is ignored");
        assertThat(Files.readAllLines(file)).hasSize(1);
    }
}
