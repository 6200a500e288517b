package org.mbcap.control;

import java.nio.BufferUnderflowException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.CharBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.Locale;
import java.util.Objects;
import java.util.Optional;
import java.util.OptionalDouble;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.copter.FlightMode;
import org.mbcap.geo.UtmPoint;
import org.mbcap.geo.UtmProjection;
import org.mbcap.protocol.ProtocolActivity;

/**
 * Encodes and decodes control messages (docs/protocol.md): little-endian like the beacons, a
 * 35-byte header, the body, and when signed a 32-byte HMAC-SHA256 over everything before it.
 *
 * <pre>
 * offset size type    field
 *  0     2    bytes   magic 'M' 'C'
 *  2     1    uint8   version (2)
 *  3     1    uint8   type: 1 status, 2 command, 3 ack
 *  4     1    uint8   flags: bit 0 signed; the other bits 0
 *  5     4    uint32  key id of the fleet key (0 when unsigned)
 *  9     8    int64   sender id
 * 17     8    int64   counter (> 0, strictly increasing per sender)
 * 25     8    int64   sent at [ms since the Unix epoch, sender's clock]
 * 33     2    uint16  body length n
 * 35     n            body
 * 35+n  32            HMAC-SHA256(fleet key, bytes 0 .. 35+n-1), when signed
 * </pre>
 *
 * <p>Signing follows the {@link ControlSecurity}: with a key every message is signed and only
 * messages signed with that key decode; insecure, messages go unsigned and signatures are not
 * checked. Decoding never throws for any content: the signature is checked before the body is
 * read, and every rule broken yields a {@link ControlDecode.Rejected}. Thread-safe.
 */
public final class ControlCodec {

    /** Bytes of the header. */
    public static final int HEADER_BYTES = 35;

    private static final byte MAGIC_0 = 'M';
    private static final byte MAGIC_1 = 'C';
    private static final int FLAG_SIGNED = 1;
    private static final int OFF_VERSION = 2;
    private static final int OFF_TYPE = 3;
    private static final int OFF_FLAGS = 4;
    private static final int OFF_KEY_ID = 5;
    private static final int OFF_BODY_LENGTH = 33;

    private static final int STATUS_FIXED = 57;
    /** Added to a southern-hemisphere UTM zone on the wire. */
    private static final int SOUTH = 100;
    private static final int COMMAND_BYTES = 18;
    private static final int ACK_FIXED = 19;
    private static final int ARMED = 1;
    private static final int POSITION_KNOWN = 2;
    private static final int BATTERY_KNOWN = 4;
    /** Status flag: the UAV cannot write its logs now (issue 23; docs/protocol.md). */
    private static final int LOG_FAILING = 8;

    private final ControlSecurity security;

    /** Creates a codec that signs and checks as {@code security} says. */
    public ControlCodec(ControlSecurity security) {
        this.security = Objects.requireNonNull(security, "security");
    }

    /** Returns how this codec authenticates. */
    public ControlSecurity security() {
        return security;
    }

    /**
     * Returns the message type of a datagram whose magic and version are right, without
     * checking anything else: a receiver can ignore the kinds it does not handle.
     */
    public static Optional<MessageType> peekType(byte[] data, int offset, int length) {
        Objects.checkFromIndexSize(offset, length, data.length);
        if (length < HEADER_BYTES || data[offset] != MAGIC_0 || data[offset + 1] != MAGIC_1
                || (data[offset + OFF_VERSION] & 0xFF) != ControlProtocol.VERSION) {
            return Optional.empty();
        }
        return MessageType.fromCode(data[offset + OFF_TYPE] & 0xFF);
    }

    // ---- encoding ---------------------------------------------------------------------------

    /** Encodes {@code e}, signed with the fleet key unless insecure. */
    public byte[] encode(Envelope e) {
        byte[] body = body(e.message());
        Optional<FleetKey> key = security.key();
        int length = HEADER_BYTES + body.length + (key.isPresent() ? FleetKey.MAC_BYTES : 0);
        if (length > ControlProtocol.MAX_DATAGRAM_BYTES) {
            throw new IllegalArgumentException("a control message of " + length + " bytes "
                    + "exceeds " + ControlProtocol.MAX_DATAGRAM_BYTES);
        }
        byte[] out = new byte[length];
        ByteBuffer buf = ByteBuffer.wrap(out).order(ByteOrder.LITTLE_ENDIAN);
        buf.put(MAGIC_0).put(MAGIC_1);
        buf.put((byte) ControlProtocol.VERSION);
        buf.put((byte) e.message().type().code());
        buf.put((byte) (key.isPresent() ? FLAG_SIGNED : 0));
        buf.putInt(key.map(FleetKey::id).orElse(0));
        buf.putLong(e.senderId());
        buf.putLong(e.counter());
        buf.putLong(e.sentAtMillis());
        buf.putShort((short) body.length);
        buf.put(body);
        if (key.isPresent()) {
            buf.put(key.get().mac(out, 0, HEADER_BYTES + body.length));
        }
        return out;
    }

    private static byte[] body(ControlMessage m) {
        ByteBuffer buf = ByteBuffer.allocate(ControlProtocol.MAX_DATAGRAM_BYTES)
                .order(ByteOrder.LITTLE_ENDIAN);
        if (m instanceof StatusReport s) {
            putStatus(buf, s);
        } else if (m instanceof Command c) {
            buf.putLong(c.requestId());
            buf.put((byte) c.action().code());
            buf.put((byte) (c.target().all() ? 1 : 0));
            buf.putLong(c.target().uavId());
        } else {
            Ack a = (Ack) m;
            buf.putLong(a.commanderId());
            buf.putLong(a.requestId());
            buf.put((byte) a.action().code());
            buf.put((byte) a.outcome().code());
            buf.put((byte) a.state().code());
            putText(buf, a.detail());
        }
        return Arrays.copyOf(buf.array(), buf.position());
    }

    private static void putStatus(ByteBuffer buf, StatusReport s) {
        buf.put((byte) s.state().code());
        buf.put((byte) s.protocol().map(p -> p.activity().ordinal() + 1).orElse(0).intValue());
        buf.put((byte) s.protocol().map(p -> p.state().id()).orElse(0).intValue());
        int flags = (s.armed() ? ARMED : 0) | (s.position().isPresent() ? POSITION_KNOWN : 0)
                | (s.battery().isPresent() ? BATTERY_KNOWN : 0)
                | (s.logFailing() ? LOG_FAILING : 0);
        buf.put((byte) flags);
        buf.putLong(s.protocol().map(ProtocolView::idAvoiding).orElse(-1L));
        buf.putShort((short) s.protocol().map(ProtocolView::event).orElse(0).intValue());
        buf.putShort((short) s.mode().customMode());
        UtmPoint p = s.position().orElse(new UtmPoint(0, 0, 0));
        buf.putDouble(p.x()).putDouble(p.y()).putDouble(p.z());
        buf.putFloat((float) s.speed());
        buf.putFloat((float) s.battery().orElse(0));
        buf.putShort((short) s.peersHeard());
        buf.putShort((short) s.missionSeq());
        buf.putInt((int) s.dropped());
        buf.put((byte) s.plane().map(z -> z.zone() + (z.north() ? 0 : SOUTH)).orElse(0)
                .intValue());
        putText(buf, s.software());
        putText(buf, s.protocolName());
    }

    private static void putText(ByteBuffer buf, String s) {
        byte[] b = s.getBytes(StandardCharsets.UTF_8);
        buf.put((byte) b.length);
        buf.put(b);
    }

    // ---- decoding ---------------------------------------------------------------------------

    /** Decodes a whole array; see {@link #decode(byte[], int, int)}. */
    public ControlDecode decode(byte[] data) {
        return decode(data, 0, data.length);
    }

    /**
     * Decodes the {@code length} bytes at {@code offset}, checking in the order of {@link
     * DropReason}: size, magic, version, type, header, signature, body. Never throws for any
     * content of the range.
     *
     * @throws IndexOutOfBoundsException only if the range itself lies outside {@code data}
     */
    public ControlDecode decode(byte[] data, int offset, int length) {
        Objects.checkFromIndexSize(offset, length, data.length);
        if (length > ControlProtocol.MAX_DATAGRAM_BYTES) {
            return reject(DropReason.OVERSIZED, length + " bytes, at most "
                    + ControlProtocol.MAX_DATAGRAM_BYTES);
        }
        if (length < HEADER_BYTES) {
            return reject(DropReason.TOO_SHORT, length + " bytes, the header needs "
                    + HEADER_BYTES);
        }
        ByteBuffer buf = ByteBuffer.wrap(data, offset, length).slice()
                .order(ByteOrder.LITTLE_ENDIAN);
        if (buf.get(0) != MAGIC_0 || buf.get(1) != MAGIC_1) {
            return reject(DropReason.BAD_MAGIC, "not a control message");
        }
        int version = buf.get(OFF_VERSION) & 0xFF;
        if (version != ControlProtocol.VERSION) {
            return reject(DropReason.UNKNOWN_VERSION, "version " + version + ", this side "
                    + "speaks " + ControlProtocol.VERSION);
        }
        int typeCode = buf.get(OFF_TYPE) & 0xFF;
        Optional<MessageType> type = MessageType.fromCode(typeCode);
        if (type.isEmpty()) {
            return reject(DropReason.UNKNOWN_TYPE, "type " + typeCode);
        }
        int flags = buf.get(OFF_FLAGS) & 0xFF;
        if ((flags & ~FLAG_SIGNED) != 0) {
            return reject(DropReason.BAD_HEADER, "unknown flags " + flags);
        }
        boolean signed = (flags & FLAG_SIGNED) != 0;
        int bodyLength = buf.getShort(OFF_BODY_LENGTH) & 0xFFFF;
        int expected = HEADER_BYTES + bodyLength + (signed ? FleetKey.MAC_BYTES : 0);
        if (expected != length) {
            return reject(DropReason.BAD_HEADER, "body of " + bodyLength + " bytes"
                    + (signed ? " plus signature" : "") + " in a datagram of " + length);
        }
        Optional<ControlDecode> auth = authenticate(data, offset, buf, signed, bodyLength);
        if (auth.isPresent()) {
            return auth.get();
        }
        long sender = buf.getLong(9);
        long counter = buf.getLong(17);
        long sentAt = buf.getLong(25);
        if (counter <= 0) {
            return reject(DropReason.MALFORMED, "counter " + counter + " is not > 0");
        }
        ByteBuffer body = ByteBuffer.wrap(data, offset + HEADER_BYTES, bodyLength).slice()
                .order(ByteOrder.LITTLE_ENDIAN);
        try {
            ControlMessage m = switch (type.get()) {
                case STATUS -> status(body);
                case COMMAND -> command(body);
                case ACK -> ack(body);
            };
            if (body.hasRemaining()) {
                return reject(DropReason.MALFORMED, body.remaining() + " bytes after the body");
            }
            return new ControlDecode.Decoded(new Envelope(sender, counter, sentAt, m),
                    security.key().isPresent());
        } catch (MalformedBody e) {
            return reject(DropReason.MALFORMED, e.getMessage());
        } catch (BufferUnderflowException e) {
            return reject(DropReason.MALFORMED, "body of " + bodyLength + " bytes is too short "
                    + "for a " + type.get().name().toLowerCase(Locale.ROOT));
        } catch (IllegalArgumentException e) {
            return reject(DropReason.MALFORMED, e.getMessage());
        }
    }

    private Optional<ControlDecode> authenticate(byte[] data, int offset, ByteBuffer buf,
            boolean signed, int bodyLength) {
        Optional<FleetKey> key = security.key();
        if (key.isEmpty()) {
            return Optional.empty();  // insecure: accept signed and unsigned alike, unchecked
        }
        if (!signed) {
            return Optional.of(reject(DropReason.UNSIGNED, "unsigned, and this side holds "
                    + "fleet key " + key.get().idHex()));
        }
        int keyId = buf.getInt(OFF_KEY_ID);
        if (keyId != key.get().id()) {
            return Optional.of(reject(DropReason.WRONG_KEY, String.format(Locale.ROOT,
                    "signed with key %08x, this side holds %s", keyId, key.get().idHex())));
        }
        int signedLength = HEADER_BYTES + bodyLength;
        byte[] mac = Arrays.copyOfRange(data, offset + signedLength, offset + signedLength
                + FleetKey.MAC_BYTES);
        if (!key.get().verify(data, offset, signedLength, mac)) {
            return Optional.of(reject(DropReason.BAD_SIGNATURE, "the HMAC does not match"));
        }
        return Optional.empty();
    }

    private static StatusReport status(ByteBuffer b) throws MalformedBody {
        if (b.remaining() < STATUS_FIXED + 2) {
            throw new MalformedBody("status body of " + b.remaining() + " bytes, at least "
                    + (STATUS_FIXED + 2));
        }
        NodeState state = NodeState.fromCode(b.get() & 0xFF).orElseThrow(() ->
                new MalformedBody("unknown node state"));
        int activity = b.get() & 0xFF;
        int protocolState = b.get() & 0xFF;
        int flags = b.get() & 0xFF;
        long idAvoiding = b.getLong();
        int event = b.getShort() & 0xFFFF;
        int mode = b.getShort();
        double x = b.getDouble();
        double y = b.getDouble();
        double z = b.getDouble();
        double speed = b.getFloat();
        double battery = b.getFloat();
        int peers = b.getShort() & 0xFFFF;
        int seq = b.getShort() & 0xFFFF;
        long dropped = b.getInt() & 0xFFFF_FFFFL;
        int zone = b.get() & 0xFF;
        String software = text(b, "software");
        String protocolName = text(b, "protocol name");
        if ((flags & ~(ARMED | POSITION_KNOWN | BATTERY_KNOWN | LOG_FAILING)) != 0) {
            throw new MalformedBody("unknown status flags " + flags);
        }
        if (activity > ProtocolActivity.values().length) {
            throw new MalformedBody("unknown protocol activity " + activity);
        }
        Optional<ProtocolView> protocol = Optional.empty();
        if (activity > 0) {
            ProtocolState ps = ProtocolState.fromId(protocolState).orElseThrow(() ->
                    new MalformedBody("unknown protocol state " + protocolState));
            protocol = Optional.of(new ProtocolView(ProtocolActivity.values()[activity - 1], ps,
                    idAvoiding, event));
        }
        Optional<UtmPoint> position = Optional.empty();
        if ((flags & POSITION_KNOWN) != 0) {
            if (!Double.isFinite(x) || !Double.isFinite(y) || !Double.isFinite(z)) {
                throw new MalformedBody("position is not finite");
            }
            position = Optional.of(new UtmPoint(x, y, z));
        }
        OptionalDouble batteryLevel = (flags & BATTERY_KNOWN) != 0 ? OptionalDouble.of(battery)
                : OptionalDouble.empty();
        Optional<UtmProjection> plane = Optional.empty();
        if (zone != 0) {
            int number = zone > SOUTH ? zone - SOUTH : zone;
            if (number < 1 || number > 60) {
                throw new MalformedBody("UTM zone code " + zone + " is none of 1-60, 101-160");
            }
            plane = Optional.of(UtmProjection.of(number, zone < SOUTH));
        }
        return new StatusReport(state, protocol, FlightMode.fromCustomMode(mode),
                (flags & ARMED) != 0, position, plane, speed, batteryLevel, peers, seq, dropped,
                software, protocolName, (flags & LOG_FAILING) != 0);
    }

    private static Command command(ByteBuffer b) throws MalformedBody {
        long requestId = b.getLong();
        int actionCode = b.get() & 0xFF;
        Action action = Action.fromCode(actionCode).orElseThrow(() ->
                new MalformedBody("unknown action " + actionCode));
        int kind = b.get() & 0xFF;
        long uav = b.getLong();
        if (kind > 1) {
            throw new MalformedBody("unknown target kind " + kind);
        }
        return new Command(requestId, action, kind == 1 ? new Target(true, uav)
                : Target.uav(uav));
    }

    private static Ack ack(ByteBuffer b) throws MalformedBody {
        long commander = b.getLong();
        long requestId = b.getLong();
        int actionCode = b.get() & 0xFF;
        Action action = Action.fromCode(actionCode).orElseThrow(() ->
                new MalformedBody("unknown action " + actionCode));
        int outcomeCode = b.get() & 0xFF;
        Outcome outcome = Outcome.fromCode(outcomeCode).orElseThrow(() ->
                new MalformedBody("unknown outcome " + outcomeCode));
        int stateCode = b.get() & 0xFF;
        NodeState state = NodeState.fromCode(stateCode).orElseThrow(() ->
                new MalformedBody("unknown node state " + stateCode));
        return new Ack(commander, requestId, action, outcome, state, text(b, "detail"));
    }

    private static String text(ByteBuffer b, String field) throws MalformedBody {
        int n = b.get() & 0xFF;
        if (n > b.remaining()) {
            throw new MalformedBody(field + " of " + n + " bytes runs past the body");
        }
        ByteBuffer slice = b.slice().limit(n);
        b.position(b.position() + n);
        try {
            CharBuffer chars = StandardCharsets.UTF_8.newDecoder()
                    .onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT).decode(slice);
            return chars.toString();
        } catch (CharacterCodingException e) {
            throw new MalformedBody(field + " is not UTF-8");
        }
    }

    private static ControlDecode reject(DropReason reason, String detail) {
        return new ControlDecode.Rejected(reason, detail);
    }

    /** A body that breaks the format; caught inside {@link #decode}. */
    private static final class MalformedBody extends Exception {
        MalformedBody(String message) {
            super(message, null, false, false);
        }
    }
}
