package org.mbcap.sim.sitl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.net.InetAddress;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.api.Test;
import org.mbcap.runtime.Clock;

/**
 * Issue 17 §8: the virtual copter starts up as the real ArduCopter does, measured against the
 * ArduCopter SITL data nobody here wrote ({@code sitl/arducopter-measured-boot.json}) and
 * watched by pymavlink ({@code boot_watch.py}: streams by REQUEST_DATA_STREAM, GUIDED, an arm
 * a second from the first heartbeat, as the measurement did). The full default start-up, at
 * 2x: about 23 s of wall time a version. (At 4x, a host at load 20 delayed the watcher by
 * more than the 1.1 s of vehicle time the arm's timing allows.)
 */
class FirmwareStartupTest {

    private static final double SPEEDUP = 2;

    private static JsonNode measured(String version) throws Exception {
        return new ObjectMapper().readTree(Path.of("src/test/resources/sitl/"
                + "arducopter-measured-boot.json").toFile()).get("versions").get(version);
    }

    /** A measured time, from the TCP connect (the data count from the spawn) [s]. */
    private static double afterConnect(JsonNode m, String key) {
        return m.get(key).get("mean").asDouble() - m.get("connect_s").get("mean").asDouble();
    }

    private static JsonNode watch(FirmwareProfile firmware, String... extra) throws Exception {
        List<String> log = new CopyOnWriteArrayList<>();
        SitlOptions options = new SitlOptions(1, List.of(HomeLocation.CMAC), 0, SPEEDUP,
                InetAddress.getLoopbackAddress(), 0, log::add).withFirmware(firmware, 1);
        try (SitlServer server = SitlServer.start(options, Clock.system())) {
            List<String> args = new ArrayList<>(List.of("--port",
                    Integer.toString(server.port(0)), "--speedup", Double.toString(SPEEDUP)));
            args.addAll(List.of(extra));
            PymavlinkPeer.Outcome o = PymavlinkPeer.script("boot_watch.py", 90,
                    args.toArray(String[]::new));
            assertThat(o.exitCode()).as(o.output()).isZero();
            String line = o.lastLine("RESULT ");
            return new ObjectMapper().readTree(line.substring("RESULT ".length()));
        }
    }

    /**
     * The heartbeat gaps [t, length] that are a boot silence: longer than {@link #SILENCE}.
     * boot_watch.py lists every gap over 1.5 s of vehicle time; at 4x a loaded 2-core host
     * that stalls the copter's thread for 0.4 s of wall time makes one of those too.
     */
    private static List<JsonNode> silences(JsonNode r) {
        List<JsonNode> out = new ArrayList<>();
        r.get("gaps").forEach(g -> {
            if (g.get(1).asDouble() > SILENCE) {
                out.add(g);
            }
        });
        return out;
    }

    /** Longer than any 4.7 gap measured (1.0 s), shorter than 3.5.7's silence (3.1 s) [s]. */
    private static final double SILENCE = 2.0;

    private static List<Integer> acks(JsonNode r, int command) {
        List<Integer> out = new ArrayList<>();
        r.path("acks").path(Integer.toString(command)).forEach(n -> out.add(n.asInt()));
        return out;
    }

    @Test
    void arducopter35StartsUpAsTheMeasuredArduCopter357() throws Exception {
        JsonNode m = measured("3.5.7");
        JsonNode r = watch(FirmwareProfile.ARDUCOPTER_3_5);

        assertThat(r.get("first_heartbeat").asDouble())
                .isCloseTo(afterConnect(m, "first_heartbeat_s"), within(0.5));
        assertThat(r.get("gps_3d_fix").asDouble())
                .isCloseTo(afterConnect(m, "gps_3d_fix_s"), within(0.6));
        assertThat(r.get("position").asDouble()).isCloseTo(r.get("gps_3d_fix").asDouble(),
                within(0.6));
        assertThat(r.get("home_position").asDouble())
                .isCloseTo(afterConnect(m, "home_position_s"), within(1.2));
        assertThat(r.get("ekf_using_gps").asDouble())
                .isCloseTo(afterConnect(m, "ekf_using_gps_s"), within(0.6));
        // Armed by a try a second: the measurement's resolution.
        assertThat(r.get("first_accepted_arm").asDouble())
                .isCloseTo(afterConnect(m, "armable_s"), within(1.1));
        assertThat(r.get("ekf_pos_horiz_abs").asDouble())
                .isLessThanOrEqualTo(r.get("first_accepted_arm").asDouble());
        // One silence, after the third heartbeat, 3.2 s between heartbeats.
        List<JsonNode> gaps = silences(r);
        assertThat(gaps).as("%s", r.get("gaps")).hasSize(1);
        JsonNode gap = m.get("hb_gaps_over_1.5s_boot").get("brake").get(0);
        assertThat(gaps.get(0).get(0).asDouble()).isCloseTo(gap.get(0).asDouble()
                - m.get("connect_s").get("mean").asDouble(), within(0.3));
        assertThat(gaps.get(0).get(1).asDouble()).isCloseTo(
                m.get("hb_max_gap_boot_s").get("mean").asDouble(), within(0.3));
        // Arming refused, with ArduCopter 3.5's pre-arm texts, about once a second.
        assertThat(r.get("refusals").asInt()).isBetween(30, 41);
        assertThat(r.get("prearm")).extracting(JsonNode::asText).contains(
                "PreArm: Waiting for Nav Checks", "PreArm: gyros still settling",
                "PreArm: EKF starting GPS checks", "PreArm: Need 3D Fix");
        // MAVLink1 out; its answers: SET_MODE acknowledged, DO_SET_MODE and REQUEST_MESSAGE
        // UNSUPPORTED (as measured), SET_MESSAGE_INTERVAL too, GET_HOME_POSITION FAILED
        // until home is set.
        assertThat(r.get("versions")).extracting(JsonNode::asInt).containsExactly(1);
        JsonNode counted = m.get("command_ack_results_count");
        assertThat(acks(r, 11)).containsOnly(0);
        assertThat(counted.get("SET_MODE(11)").has("0")).isTrue();
        assertThat(acks(r, 176)).containsOnly(3);
        assertThat(counted.get("DO_SET_MODE(176)").has("3")).isTrue();
        assertThat(acks(r, 512)).containsOnly(3);
        assertThat(counted.get("REQUEST_MESSAGE(512)").has("3")).isTrue();
        assertThat(acks(r, 511)).containsOnly(3);
        assertThat(acks(r, 410)).contains(4, 0);
        assertThat(acks(r, 410).indexOf(0)).isGreaterThan(acks(r, 410).lastIndexOf(4));
        // The mode shows in the next 1 Hz heartbeat (measured 0.02-1.04 s), none comes early.
        assertThat(r.get("set_mode_to_heartbeat").asDouble()).isBetween(0.0,
                m.get("set_mode_to_heartbeat_all_s").get("max").asDouble() + 0.2);
        assertThat(r.get("shortest_heartbeat_interval").asDouble())
                .as("heartbeats [t, mode]: %s", r.get("heartbeats")).isGreaterThan(0.75);
    }

    @Test
    void arducopter4StartsUpAsTheMeasuredArduCopter47() throws Exception {
        JsonNode m = measured("4.7");
        JsonNode r = watch(FirmwareProfile.ARDUCOPTER_4, "--mavlink2");

        assertThat(r.get("first_heartbeat").asDouble())
                .isCloseTo(afterConnect(m, "first_heartbeat_s"), within(0.5));
        assertThat(r.get("gps_3d_fix").asDouble())
                .isCloseTo(afterConnect(m, "gps_3d_fix_s"), within(0.6));
        assertThat(r.get("home_position").asDouble())
                .isCloseTo(afterConnect(m, "home_position_s"), within(1.2));
        assertThat(r.get("first_accepted_arm").asDouble())
                .isCloseTo(afterConnect(m, "armable_s"), within(1.1));
        assertThat(silences(r)).as("%s", r.get("gaps")).isEmpty();
        assertThat(r.get("prearm")).extracting(JsonNode::asText).contains(
                "PreArm: GPS 1: Bad fix", "PreArm: AHRS: waiting for home",
                "PreArm: Need Position Estimate");
        assertThat(r.get("versions")).extracting(JsonNode::asInt).containsExactly(2);
        // No COMMAND_ACK for SET_MODE; a heartbeat at once instead (4 ms measured): an extra
        // one between two of the 1 Hz ones.
        assertThat(acks(r, 11)).isEmpty();
        assertThat(r.get("shortest_heartbeat_interval").asDouble())
                .as("heartbeats [t, mode]: %s", r.get("heartbeats")).isLessThan(0.6);
        assertThat(acks(r, 176)).containsOnly(0);
        assertThat(acks(r, 512)).containsOnly(0);
        assertThat(acks(r, 511)).containsOnly(0);
        assertThat(acks(r, 410)).contains(4, 0);
    }
}
