package org.mbcap.uav.mavlink;

import io.dronefleet.mavlink.MavlinkDialect;
import io.dronefleet.mavlink.annotations.MavlinkMessageInfo;
import io.dronefleet.mavlink.ardupilotmega.ArdupilotmegaDialect;
import io.dronefleet.mavlink.protocol.MavlinkPacket;
import io.dronefleet.mavlink.protocol.MavlinkPacketReader;
import io.dronefleet.mavlink.serialization.payload.reflection.ReflectionPayloadDeserializer;
import java.io.FilterInputStream;
import java.io.IOException;
import java.io.InputStream;

/**
 * Reads MAVLink messages from a byte stream and counts what it has to throw away.
 *
 * <p>It does what {@code MavlinkConnection.next()} does (mavlink-notes §1.2: find a frame,
 * check its CRC with the message's crc_extra, deserialize; on failure drop one byte and
 * rescan), but with the ArduPilot dialect for every sender (so ardupilot-only messages are not
 * lost before the first heartbeat) and with a counter for each way a frame can fail. A frame
 * with an unknown id is rescanned like a corrupt one: its checksum cannot be checked, and
 * trusting its length field could swallow good frames after a garbage 0xFD byte.
 *
 * <p>Not thread-safe: the link's reader thread owns it.
 */
final class FrameDecoder {

    private static final MavlinkDialect DIALECT = new ArdupilotmegaDialect();

    private final CountingInputStream in;
    private final MavlinkPacketReader reader;
    private final ReflectionPayloadDeserializer deserializer = new ReflectionPayloadDeserializer();
    private final LinkCounters counters;
    private long delivered;
    private long reportedSkipped;
    private byte[] lastFrame = new byte[0];

    FrameDecoder(InputStream input, LinkCounters counters) {
        this.in = new CountingInputStream(input, counters);
        this.reader = new MavlinkPacketReader(in);
        this.counters = counters;
    }

    /**
     * Returns the next message that decodes.
     *
     * @throws IOException at the end of the stream ({@code java.io.EOFException}) or when the
     *     transport fails
     */
    InboundMessage next() throws IOException {
        while (true) {
            MavlinkPacket packet;
            try {
                packet = reader.next();
            } catch (IOException e) {
                reportSkipped(in.count - delivered);  // the tail after the last frame
                throw e;
            }
            int id = packet.getMessageId();
            if (!DIALECT.supports(id)) {
                counters.unknownMessages.incrementAndGet();
                reader.drop();
                continue;
            }
            Class<?> type = DIALECT.resolve(id);
            MavlinkMessageInfo info = type.getAnnotation(MavlinkMessageInfo.class);
            if (info == null || !packet.validateCrc(info.crc())) {
                counters.crcErrors.incrementAndGet();
                reader.drop();
                continue;
            }
            Object payload;
            try {
                payload = deserializer.deserialize(packet.getPayload(), type);
            } catch (RuntimeException e) {
                counters.decodeErrors.incrementAndGet();
                reader.drop();
                continue;
            }
            // Everything read so far that is not in a delivered frame was skipped.
            lastFrame = packet.getRawBytes();
            delivered += lastFrame.length;
            reportSkipped(in.count - delivered);
            counters.messagesReceived.incrementAndGet();
            return new InboundMessage(packet.getSystemId(), packet.getComponentId(),
                    packet.isMavlink2(), payload);
        }
    }

    /** Returns the whole frame (header to checksum) of the message {@link #next} returned. */
    byte[] lastFrame() {
        return lastFrame;
    }

    private void reportSkipped(long skipped) {
        // May briefly run ahead by frames the reader has buffered but not yet delivered; it
        // comes back down as they are delivered.
        counters.bytesSkipped.addAndGet(skipped - reportedSkipped);
        reportedSkipped = skipped;
    }

    /** Counts the bytes the packet reader takes from the transport. */
    private static final class CountingInputStream extends FilterInputStream {
        private final LinkCounters counters;
        private long count;

        CountingInputStream(InputStream in, LinkCounters counters) {
            super(in);
            this.counters = counters;
        }

        @Override
        public int read() throws IOException {
            int b = super.read();
            if (b >= 0) {
                count++;
                counters.bytesReceived.incrementAndGet();
            }
            return b;
        }

        @Override
        public int read(byte[] b, int off, int len) throws IOException {
            int n = super.read(b, off, len);
            if (n > 0) {
                count += n;
                counters.bytesReceived.addAndGet(n);
            }
            return n;
        }
    }
}
