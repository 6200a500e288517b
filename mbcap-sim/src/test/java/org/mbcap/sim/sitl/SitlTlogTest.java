package org.mbcap.sim.sitl;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.common.ParamRequestList;
import io.dronefleet.mavlink.common.ParamValue;
import io.dronefleet.mavlink.minimal.Heartbeat;
import java.net.InetAddress;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.api.io.TempDir;
import org.mbcap.runtime.Clock;

/**
 * {@code sitl --tlog DIR}: each copter writes a .tlog of its link, which pymavlink's
 * mavlogdump.py (the tool MAVExplorer is built on) reads back frame for frame (issue 22,
 * item 4).
 */
class SitlTlogTest {

    /** Both firmwares: 3.5.7's frames are MAVLink1, 4.x's MAVLink2; the tlog holds either. */
    @ParameterizedTest
    @EnumSource(FirmwareProfile.class)
    void aTlogOfTheLinkReadsBackWithMavlogdump(FirmwareProfile firmware, @TempDir Path dir)
            throws Exception {
        List<String> log = new CopyOnWriteArrayList<>();
        long before = System.currentTimeMillis() * 1000;
        int heartbeats = 0;
        int params = 0;
        try (SitlServer server = SitlServer.start(new SitlOptions(1, List.of(HomeLocation.CMAC),
                0, 1, InetAddress.getLoopbackAddress(), 0, log::add).withFirmware(firmware, 0)
                .withTlog(dir), Clock.system())) {
            assertThat(server.tlog(0)).contains(dir.resolve("copter-1.tlog"));
            try (TestGcs gcs = new TestGcs(server.port(0))) {
                for (; heartbeats < 2; heartbeats++) {
                    assertThat(gcs.next(Heartbeat.class, 3000)).isNotNull();
                }
                gcs.send(ParamRequestList.builder().targetSystem(1).targetComponent(1).build());
                for (; params < 20; params++) {
                    assertThat(gcs.next(ParamValue.class, 3000)).isNotNull();
                }
            }
        }
        // The end of this millisecond: frames of the same millisecond carry its microseconds.
        long after = (System.currentTimeMillis() + 1) * 1000;
        Path tlog = dir.resolve("copter-1.tlog");

        // The format by hand: 8-byte big-endian microseconds, then one whole frame: MAVLink1
        // (0xFE, the copter's on 3.5.7) or MAVLink2 (0xFD, the ground station's, and 4.x's).
        ByteBuffer b = ByteBuffer.wrap(Files.readAllBytes(tlog));
        long last = 0;
        int frames = 0;
        int v1 = 0;
        while (b.hasRemaining()) {
            long t = b.getLong();
            assertThat(t).isBetween(Math.max(before, last), after);
            last = t;
            int start = b.get(b.position()) & 0xFF;
            assertThat(start).as("MAVLink start byte").isIn(0xFD, 0xFE);
            int len = b.get(b.position() + 1) & 0xFF;
            if (start == 0xFE) {
                v1++;
                b.position(b.position() + 8 + len);
            } else {
                boolean signed = (b.get(b.position() + 2) & 1) != 0;
                b.position(b.position() + 12 + len + (signed ? 13 : 0));
            }
            frames++;
        }
        assertThat(frames).isGreaterThan(heartbeats + params);
        // What the copter sent is in its firmware's MAVLink version.
        assertThat(v1 > heartbeats + params / 2).as("MAVLink1 frames: " + v1)
                .isEqualTo(firmware.mavlink1());

        // pymavlink reads it: what the copter sent and what the ground station sent.
        PymavlinkPeer.Outcome dump = PymavlinkPeer.tool("mavlogdump.py", 120, "--types",
                "HEARTBEAT,PARAM_VALUE,PARAM_REQUEST_LIST", tlog.toString());
        assertThat(dump.exitCode()).as(dump.output()).isZero();
        List<String> lines = dump.output().lines().toList();
        assertThat(lines.stream().filter(l -> l.contains("PARAM_REQUEST_LIST {")).count())
                .as(dump.output()).isEqualTo(1);
        assertThat(lines.stream().filter(l -> l.contains("HEARTBEAT {")).count())
                .isGreaterThanOrEqualTo(2);
        assertThat(lines.stream().filter(l -> l.contains("PARAM_VALUE {")).count())
                .isGreaterThanOrEqualTo(params);
        assertThat(dump.output()).contains("param_id : ACRO_BAL_PITCH");
    }
}
