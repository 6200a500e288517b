package org.mbcap.sim.sitl;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetAddress;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.api.Test;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.UtmPoint;
import org.mbcap.runtime.Clock;

/**
 * pymavlink as a ground station against copters served in-process on real loopback TCP
 * (issue 5 §1, "what must be shown"): src/test/resources/sitl/gcs_flight.py decodes heartbeat
 * and mode, sees no telemetry before asking, requests streams and measures their rates, reads
 * and sets WPNAV_SPEED, uploads a take-off, 4 waypoints and a LAND answering MISSION_REQUEST,
 * downloads them back, flies GUIDED take-off then AUTO, sees every MISSION_ITEM_REACHED and
 * "Reached command #N", and the copter land and disarm; the peak ground speed shows the
 * PARAM_SET reached the model. Here: the script's verdict, and that the copters live on after
 * the ground station hung up.
 */
class PymavlinkGroundStationTest {

    private static final double SPEEDUP = 10;

    @Test
    void aPymavlinkGroundStationFliesAMissionAndTheCopterOutlivesTheLink() throws Exception {
        List<String> log = new CopyOnWriteArrayList<>();
        SitlOptions options = new SitlOptions(2, List.of(HomeLocation.CMAC), 0, SPEEDUP,
                InetAddress.getLoopbackAddress(), 0, log::add)
                // The 4.x protocol, ready at once: what this test checks is not the start-up.
                .withFirmware(FirmwareProfile.ARDUCOPTER_4, 0);
        try (SitlServer server = SitlServer.start(options, Clock.system())) {
            PymavlinkPeer.Outcome o = PymavlinkPeer.script("gcs_flight.py", 180,
                    Integer.toString(server.port(0)), Double.toString(SPEEDUP));
            System.out.println("gcs_flight.py: " + o.lastLine("RESULT"));
            assertThat(o.exitCode()).as(o.output()).isZero();
            assertThat(o.lastLine("RESULT")).startsWith("RESULT ok")
                    .contains("reached=1,2,3,4,5,6").contains("wpnav_speed=500.0");

            SitlCopter flown = server.copter(0);
            assertThat(flown.parameterValue("WPNAV_SPEED")).isEqualTo(500.0);
            assertThat(flown.state().armed()).isFalse();
            assertThat(flown.state().landed()).isTrue();
            UtmPoint landedAt = flown.truePosition();
            UtmPoint home = server.geoFrame().toPlane(HomeLocation.CMAC.point());
            // LAND where WP 5 left it: about half a leg east of home.
            assertThat(Math.hypot(landedAt.x() - home.x(), landedAt.y() - home.y()))
                    .isBetween(20.0, 35.0);

            // The link is gone, the vehicle is not: its clock and physics go on.
            long before = flown.now();
            Thread.sleep(300);
            assertThat(flown.now()).isGreaterThan(before);
            waitFor(() -> server.sessions(0).isEmpty());
            assertThat(log).anyMatch(l -> l.contains("closed:") && l.contains("0 failed"));

            // The other copter was not touched: on its port, disarmed, at home.
            SitlCopter other = server.copter(1);
            assertThat(other.state().armed()).isFalse();
            assertThat(other.mode()).isEqualTo(FlightMode.STABILIZE);
            assertThat(other.parameterValue("WPNAV_SPEED")).isEqualTo(1000.0);
            assertThat(server.port(1)).isNotEqualTo(server.port(0));
        }
    }

    private static void waitFor(java.util.function.BooleanSupplier condition)
            throws InterruptedException {
        long end = System.nanoTime() + 5_000_000_000L;
        while (!condition.getAsBoolean() && System.nanoTime() < end) {
            Thread.sleep(20);
        }
        assertThat(condition.getAsBoolean()).as("condition within 5 s").isTrue();
    }
}
