package org.mbcap.sim.sitl;

import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.annotations.MavlinkFieldInfo;
import io.dronefleet.mavlink.annotations.MavlinkMessageInfo;
import io.dronefleet.mavlink.protocol.MavlinkPacket;
import io.dronefleet.mavlink.serialization.payload.reflection.ReflectionPayloadSerializer;
import java.io.IOException;
import java.io.OutputStream;
import java.lang.reflect.Method;
import java.util.Arrays;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;

/**
 * Writes a copter's messages as its firmware does: MAVLink2 through io.dronefleet, or, for
 * ArduCopter 3.5.7 (which talks MAVLink1 on SERIAL0, arducopter-measured.md §7), proper
 * MAVLink1 frames: the payload without its MAVLink2 extension fields (io.dronefleet's {@code
 * send1} would keep them, mavlink-notes §1.6), and nothing for a message id above 255, which
 * MAVLink1 cannot carry. Used by one writer thread.
 */
final class FrameWriter {

    private static final Map<Class<?>, Integer> BASE_LENGTH = new ConcurrentHashMap<>();
    private static boolean warm;

    private final MavlinkConnection connection;
    private final OutputStream out;
    private final boolean mavlink1;
    private final ReflectionPayloadSerializer serializer = new ReflectionPayloadSerializer();
    private int sequence;

    FrameWriter(MavlinkConnection connection, OutputStream out, boolean mavlink1) {
        this.connection = connection;
        this.out = out;
        this.mavlink1 = mavlink1;
    }

    /** Sends {@code payload} from {@code systemId}/{@code componentId}. */
    void send(int systemId, int componentId, Object payload) throws IOException {
        if (!mavlink1) {
            connection.send2(systemId, componentId, payload);
            return;
        }
        MavlinkMessageInfo info = payload.getClass().getAnnotation(MavlinkMessageInfo.class);
        if (info == null || info.id() > 255) {
            return;
        }
        byte[] full = serializer.serialize(payload);
        byte[] base = Arrays.copyOf(full, Math.min(full.length, baseLength(payload.getClass())));
        MavlinkPacket packet = MavlinkPacket.createMavlink1Packet(sequence++ & 0xFF, systemId,
                componentId, info.id(), info.crc(), base);
        out.write(packet.getRawBytes());
        out.flush();
    }

    /**
     * Writes and reads back a few messages in both versions, once per JVM: the first frame
     * io.dronefleet serializes costs it a few hundred milliseconds of reflection, which
     * would otherwise delay a copter's first heartbeat past its measured time.
     */
    static synchronized void warmUp() {
        if (warm) {
            return;
        }
        warm = true;
        try {
            java.io.ByteArrayOutputStream bytes = new java.io.ByteArrayOutputStream();
            MavlinkConnection c = MavlinkConnection.create(java.io.InputStream.nullInputStream(),
                    bytes);
            for (boolean v1 : new boolean[] {false, true}) {
                FrameWriter w = new FrameWriter(c, bytes, v1);
                w.send(1, 1, io.dronefleet.mavlink.minimal.Heartbeat.builder().build());
                w.send(1, 1, StatusText.of(io.dronefleet.mavlink.common.MavSeverity
                        .MAV_SEVERITY_INFO, "warm-up"));
                w.send(1, 1, io.dronefleet.mavlink.common.GlobalPositionInt.builder().build());
            }
            MavlinkConnection back = MavlinkConnection.create(
                    new java.io.ByteArrayInputStream(bytes.toByteArray()),
                    java.io.OutputStream.nullOutputStream());
            for (int i = 0; i < 6; i++) {
                back.next();
            }
        } catch (IOException | RuntimeException e) {
            // Only a warm-up: the real frames will say what is wrong.
        }
    }

    /** Returns the MAVLink1 payload length of {@code type}: its fields but the extensions. */
    static int baseLength(Class<?> type) {
        return BASE_LENGTH.computeIfAbsent(type, t -> {
            int n = 0;
            for (Method m : t.getMethods()) {
                MavlinkFieldInfo f = m.getAnnotation(MavlinkFieldInfo.class);
                if (f != null && !f.extension()) {
                    n += f.unitSize() * Math.max(1, f.arraySize());
                }
            }
            return n;
        });
    }
}
