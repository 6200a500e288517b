package org.mbcap.uav.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.ByteArrayInputStream;
import java.io.EOFException;
import java.io.IOException;
import org.mbcap.runtime.ManualClock;

/**
 * Coverage-guided fuzzing of the MAVLink input path (issue 7): whatever bytes the flight
 * controller's line carries, the frame decoder returns the frames whose checksum holds and
 * counts the rest, the copter handles every frame it returns, and nothing but the end of the
 * stream stops it. Seeds are real frames from io.dronefleet (docs/fuzzing.md).
 */
class MavlinkFrameFuzzTest {

    /** The shortest MAVLink frame: a v1 header of 6 bytes and a 2-byte checksum. */
    private static final int MIN_FRAME = 8;

    @FuzzTest
    void anyBytesFromTheFlightControllerAreParsedOrSkipped(byte[] line) throws IOException {
        LinkCounters counters = new LinkCounters();
        FrameDecoder decoder = new FrameDecoder(new ByteArrayInputStream(line), counters);
        MavlinkCopter copter = new MavlinkCopter(LinkSpecParser.parse("udpin:0"),
                MavlinkCopterConfig.DEFAULTS, new ManualClock(0));
        int frames = 0;
        try {
            while (true) {
                copter.receive(decoder.next());
                frames++;
            }
        } catch (EOFException end) {
            // the whole line was read
        }
        assertThat(frames).isLessThanOrEqualTo(line.length / MIN_FRAME);
        assertThat(counters.messagesReceived.get()).isEqualTo(frames);
        copter.telemetry().ifPresent(t -> assertThat(Double.isFinite(t.position().x())
                && Double.isFinite(t.position().y())).as(t.toString()).isTrue());
    }
}
