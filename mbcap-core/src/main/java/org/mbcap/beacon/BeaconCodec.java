package org.mbcap.beacon;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import org.mbcap.geo.UtmPoint;

/**
 * Encodes and decodes the beacon wire format of paper Fig. 3 (reference §2.1): little-endian,
 * no padding, a 40-byte header followed by n points.
 *
 * <pre>
 * offset size type     field
 *  0     8    int64    sender id
 *  8     2    int16    event (16-bit counter)
 * 10     2    int16    state id (0..5)
 * 12     2    int16    landing (0 or 1)
 * 14     8    int64    id avoiding, or -1
 * 22     4    float32  planned speed [m/s]
 * 26     4    float32  current speed [m/s]
 * 30     8    int64    age of the data [ns]
 * 38     2    int16    n, points that follow (0..59)
 * 40     n*24 float64  x, y, z per point (MBCAP-e), or n*12 float32 (MBCAP-i)
 * </pre>
 *
 * <p>An authentication trailer after the points ({@link BeaconTrailer}) is skipped here;
 * {@link BeaconVerifier} checks it.
 *
 * <p>Decoding never throws: every malformed datagram yields a {@link DecodeResult.Rejected}.
 * Instances are immutable and thread-safe.
 */
public final class BeaconCodec {

    /** Bytes before the first point. */
    public static final int HEADER_BYTES = 40;
    /** Largest UDP payload that fits an Ethernet/Wi-Fi frame: 1500 - 20 - 8 (reference §2.3). */
    public static final int MAX_DATAGRAM_BYTES = 1472;

    private static final int OFF_EVENT = 8;
    private static final int OFF_STATE = 10;
    private static final int OFF_LANDING = 12;
    private static final int OFF_ID_AVOIDING = 14;
    private static final int OFF_PLANNED_SPEED = 22;
    private static final int OFF_SPEED = 26;
    private static final int OFF_AGE = 30;
    static final int OFF_COUNT = 38;

    private final PointEncoding encoding;

    /** Creates a codec that carries points as {@code encoding} says. */
    public BeaconCodec(PointEncoding encoding) {
        this.encoding = encoding;
    }

    /** Returns how this codec carries points. */
    public PointEncoding encoding() {
        return encoding;
    }

    /** Returns the datagram size of a beacon with {@code points} points [bytes]. */
    public int size(int points) {
        return HEADER_BYTES + points * encoding.bytesPerPoint();
    }

    /** Encodes {@code beacon} into a new array of exactly {@link #size(int)} bytes. */
    public byte[] encode(Beacon beacon) {
        byte[] out = new byte[size(beacon.points().size())];
        encode(beacon, out);
        return out;
    }

    /**
     * Encodes {@code beacon} at the start of {@code out} and returns the bytes written.
     *
     * @throws IllegalArgumentException if {@code out} is too small
     */
    public int encode(Beacon beacon, byte[] out) {
        int n = beacon.points().size();
        int length = size(n);
        if (out.length < length) {
            throw new IllegalArgumentException("buffer of " + out.length + " bytes, beacon needs "
                    + length);
        }
        ByteBuffer buf = ByteBuffer.wrap(out, 0, length).order(ByteOrder.LITTLE_ENDIAN);
        buf.putLong(beacon.senderId());
        buf.putShort((short) beacon.event());
        buf.putShort((short) beacon.state().id());
        buf.putShort((short) (beacon.landing() ? 1 : 0));
        buf.putLong(beacon.idAvoiding());
        buf.putFloat(beacon.plannedSpeed());
        buf.putFloat(beacon.speed());
        buf.putLong(beacon.ageNanos());
        buf.putShort((short) n);
        for (UtmPoint p : beacon.points()) {
            if (encoding == PointEncoding.DOUBLE) {
                buf.putDouble(p.x()).putDouble(p.y()).putDouble(p.z());
            } else {
                buf.putFloat((float) p.x()).putFloat((float) p.y()).putFloat((float) p.z());
            }
        }
        return length;
    }

    /**
     * Rewrites, in place, the fields a resend of the same prediction updates (reference §2.2:
     * state, landing, id avoiding and a fresh age; event too, which changes with the state),
     * so a resend costs no allocation.
     */
    public static void patch(byte[] encoded, int event, ProtocolState state, boolean landing,
            long idAvoiding, long ageNanos) {
        ByteBuffer buf = ByteBuffer.wrap(encoded).order(ByteOrder.LITTLE_ENDIAN);
        buf.putShort(OFF_EVENT, (short) event);
        buf.putShort(OFF_STATE, (short) state.id());
        buf.putShort(OFF_LANDING, (short) (landing ? 1 : 0));
        buf.putLong(OFF_ID_AVOIDING, idAvoiding);
        buf.putLong(OFF_AGE, ageNanos);
    }

    /**
     * Reads the age field of an encoded beacon without decoding it [ns]: for a receiver that
     * must date a resend whose other bytes it has seen (reference §2.2). Returns -1 if the
     * range is shorter than a header; the value is not checked otherwise.
     */
    public static long peekAgeNanos(byte[] data, int offset, int length) {
        Objects.checkFromIndexSize(offset, length, data.length);
        if (length < HEADER_BYTES) {
            return -1;
        }
        return ByteBuffer.wrap(data, offset, length).order(ByteOrder.LITTLE_ENDIAN)
                .getLong(offset + OFF_AGE);
    }

    /**
     * Tells whether two encoded beacons, each from index 0, are the same but for the age
     * field: a resend of one prediction (reference §2.2) whose state fields did not change.
     */
    public static boolean sameButAge(byte[] a, int lengthA, byte[] b, int lengthB) {
        return lengthA == lengthB && lengthA >= HEADER_BYTES
                && Arrays.equals(a, 0, OFF_AGE, b, 0, OFF_AGE)
                && Arrays.equals(a, OFF_AGE + Long.BYTES, lengthA, b, OFF_AGE + Long.BYTES,
                        lengthB);
    }

    /** Decodes a whole array; see {@link #decode(byte[], int, int)}. */
    public DecodeResult decode(byte[] data) {
        return decode(data, 0, data.length);
    }

    /**
     * Decodes the {@code length} bytes at {@code offset}. Returns the beacon, or the first rule
     * it breaks: too short, a bad point count, a length that does not match the count, an
     * unknown state, a landing flag other than 0/1, NaN or infinite numbers, a negative speed or
     * a negative age. Never throws for any content of the range.
     *
     * @throws IndexOutOfBoundsException only if the range itself lies outside {@code data}
     */
    public DecodeResult decode(byte[] data, int offset, int length) {
        Objects.checkFromIndexSize(offset, length, data.length);
        if (length < HEADER_BYTES) {
            return reject(RejectReason.TOO_SHORT, length + " bytes, header needs "
                    + HEADER_BYTES);
        }
        ByteBuffer buf = ByteBuffer.wrap(data, offset, length).slice()
                .order(ByteOrder.LITTLE_ENDIAN);
        int n = buf.getShort(OFF_COUNT);
        if (n < 0 || n > Beacon.MAX_POINTS) {
            return reject(RejectReason.BAD_POINT_COUNT, n + " points, at most "
                    + Beacon.MAX_POINTS);
        }
        if (length != size(n) && !BeaconTrailer.present(data, offset, length, size(n))) {
            return reject(RejectReason.LENGTH_MISMATCH, length + " bytes for " + n + " "
                    + encoding.name().toLowerCase(Locale.ROOT) + " points, expected "
                    + size(n));
        }
        int stateId = buf.getShort(OFF_STATE);
        ProtocolState state = ProtocolState.fromId(stateId).orElse(null);
        if (state == null) {
            return reject(RejectReason.UNKNOWN_STATE, "state id " + stateId);
        }
        int landing = buf.getShort(OFF_LANDING);
        if (landing != 0 && landing != 1) {
            return reject(RejectReason.BAD_LANDING_FLAG, "landing flag " + landing);
        }
        float plannedSpeed = buf.getFloat(OFF_PLANNED_SPEED);
        float speed = buf.getFloat(OFF_SPEED);
        if (!Float.isFinite(plannedSpeed) || !Float.isFinite(speed)) {
            return reject(RejectReason.NOT_FINITE, "speeds " + plannedSpeed + ", " + speed);
        }
        if (plannedSpeed < 0 || speed < 0) {
            return reject(RejectReason.NEGATIVE_SPEED, "speeds " + plannedSpeed + ", " + speed);
        }
        long age = buf.getLong(OFF_AGE);
        if (age < 0) {
            return reject(RejectReason.NEGATIVE_AGE, "age " + age + " ns");
        }
        List<UtmPoint> points = new ArrayList<>(n);
        int pos = HEADER_BYTES;
        for (int i = 0; i < n; i++) {
            double x;
            double y;
            double z;
            if (encoding == PointEncoding.DOUBLE) {
                x = buf.getDouble(pos);
                y = buf.getDouble(pos + 8);
                z = buf.getDouble(pos + 16);
            } else {
                x = buf.getFloat(pos);
                y = buf.getFloat(pos + 4);
                z = buf.getFloat(pos + 8);
            }
            pos += encoding.bytesPerPoint();
            if (!Double.isFinite(x) || !Double.isFinite(y) || !Double.isFinite(z)) {
                return reject(RejectReason.NOT_FINITE, "point " + i + " (" + x + ", " + y + ", "
                        + z + ")");
            }
            points.add(new UtmPoint(x, y, z));
        }
        return new DecodeResult.Decoded(new Beacon(buf.getLong(0),
                Short.toUnsignedInt(buf.getShort(OFF_EVENT)), state, landing == 1,
                buf.getLong(OFF_ID_AVOIDING), plannedSpeed, speed, age, points));
    }

    private static DecodeResult reject(RejectReason reason, String detail) {
        return new DecodeResult.Rejected(reason, detail);
    }
}
