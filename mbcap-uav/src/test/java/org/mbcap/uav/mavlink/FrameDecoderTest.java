package org.mbcap.uav.mavlink;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.common.MavSeverity;
import io.dronefleet.mavlink.common.Statustext;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import io.dronefleet.mavlink.minimal.MavType;
import io.dronefleet.mavlink.protocol.MavlinkPacket;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.util.Arrays;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** Real MAVLink bytes with noise in between: every good frame survives, the rest is counted. */
class FrameDecoderTest {

    @Test
    void garbageTruncatedAndUnknownFramesAreSkippedAndCounted() throws IOException {
        byte[] garbage = garbage(50);
        byte[] heartbeat = frame(heartbeat());
        byte[] truncated = Arrays.copyOf(frame(heartbeat()), 12);
        byte[] status = frame(Statustext.builder().severity(MavSeverity.MAV_SEVERITY_INFO)
                .text("after the noise").build());
        byte[] unknown = unknownFrame();
        ByteArrayOutputStream in = new ByteArrayOutputStream();
        for (byte[] part : new byte[][] {garbage, heartbeat, truncated, status, unknown,
            heartbeat, garbage}) {
            in.write(part);
        }
        LinkCounters counters = new LinkCounters();
        FrameDecoder decoder = new FrameDecoder(new ByteArrayInputStream(in.toByteArray()),
                counters);

        assertThat(decoder.next().payload()).isInstanceOf(Heartbeat.class);
        InboundMessage text = decoder.next();
        assertThat(((Statustext) text.payload()).text()).isEqualTo("after the noise");
        assertThat(text.mavlink2()).isTrue();
        assertThat(text.systemId()).isEqualTo(1);
        assertThat(decoder.next().payload()).isInstanceOf(Heartbeat.class);
        assertThatThrownBy(decoder::next).isInstanceOf(EOFException.class);

        LinkStats s = counters.snapshot();
        assertThat(s.messagesReceived()).isEqualTo(3);
        assertThat(s.bytesReceived()).isEqualTo(in.size());
        assertThat(s.bytesSkipped()).isEqualTo(2L * garbage.length + truncated.length
                + unknown.length);
        assertThat(s.unknownMessages()).isEqualTo(1);
        assertThat(s.crcErrors()).isGreaterThanOrEqualTo(1);
    }

    @Test
    void aCorruptedByteCostsOnlyItsFrame() throws IOException {
        byte[] good = frame(heartbeat());
        byte[] bad = frame(heartbeat());
        bad[bad.length - 4] ^= 0x5A;  // a payload byte: the CRC no longer matches
        ByteArrayOutputStream in = new ByteArrayOutputStream();
        in.write(bad);
        in.write(good);
        LinkCounters counters = new LinkCounters();
        FrameDecoder decoder = new FrameDecoder(new ByteArrayInputStream(in.toByteArray()),
                counters);
        assertThat(decoder.next().payload()).isInstanceOf(Heartbeat.class);
        assertThat(counters.snapshot().crcErrors()).isEqualTo(1);
        assertThat(counters.snapshot().bytesSkipped()).isEqualTo(bad.length);
    }

    @Test
    void aTransportErrorEndsTheReadAndKeepsTheCounts() throws IOException {
        byte[] good = frame(heartbeat());
        InputStream failing = new InputStream() {
            private int i;

            @Override
            public int read() throws IOException {
                if (i < good.length) {
                    return good[i++] & 0xFF;
                }
                throw new IOException("port unplugged");
            }
        };
        LinkCounters counters = new LinkCounters();
        FrameDecoder decoder = new FrameDecoder(failing, counters);
        assertThat(decoder.next().payload()).isInstanceOf(Heartbeat.class);
        assertThatThrownBy(decoder::next).hasMessage("port unplugged");
        assertThat(counters.snapshot().messagesReceived()).isEqualTo(1);
    }

    static Heartbeat heartbeat() {
        return Heartbeat.builder().type(MavType.MAV_TYPE_QUADROTOR)
                .autopilot(MavAutopilot.MAV_AUTOPILOT_ARDUPILOTMEGA).customMode(4)
                .mavlinkVersion(3).build();
    }

    /** Returns {@code payload} as one MAVLink 2 frame from system 1, component 1. */
    static byte[] frame(Object payload) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        MavlinkConnection.create(InputStream.nullInputStream(), out).send2(1, 1, payload);
        return out.toByteArray();
    }

    /** A well-formed MAVLink 2 frame of message id 60000, which no dialect here knows. */
    static byte[] unknownFrame() {
        byte[] payload = new byte[20];
        Arrays.fill(payload, (byte) 0x11);
        return MavlinkPacket.createUnsignedMavlink2Packet(7, 1, 1, 60000, 0, payload)
                .getRawBytes();
    }

    /** Noise without the MAVLink start bytes 0xFD and 0xFE, so no false frame can start. */
    static byte[] garbage(int n) {
        SplittableRandom random = new SplittableRandom(42);
        byte[] b = new byte[n];
        for (int i = 0; i < n; i++) {
            int v;
            do {
                v = random.nextInt(256);
            } while (v == 0xFD || v == 0xFE);
            b[i] = (byte) v;
        }
        return b;
    }
}
