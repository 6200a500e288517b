package org.mbcap.sim.sitl;

import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MavFrame;
import io.dronefleet.mavlink.common.MavMissionResult;
import io.dronefleet.mavlink.common.MavMissionType;
import io.dronefleet.mavlink.common.MavSeverity;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.Statustext;
import io.dronefleet.mavlink.util.EnumValue;
import java.util.function.Consumer;
import java.util.function.IntSupplier;
import java.util.function.Supplier;

/**
 * The mission upload and download state machine of ArduPilot's {@code MissionItemProtocol}
 * (mavlink-notes §2.6), for mission type MISSION, with nothing but the vehicle clock it is
 * given:
 * <ul>
 * <li>upload: MISSION_COUNT truncates the store and starts requesting; each item is asked for
 * with <b>MISSION_REQUEST</b> (never _INT); an item must come from the uploader (else DENIED)
 * with the requested seq (else INVALID_SEQUENCE, and the upload goes on); after the last,
 * "Flight plan received" and MISSION_ACK ACCEPTED. Without an item the request is repeated
 * after 1 s, and after 8 s the upload ends with OPERATION_CANCELLED and "Mission upload
 * timeout". A new COUNT from the uploader restarts; from anyone else it is DENIED;</li>
 * <li>download: MISSION_REQUEST_LIST gives MISSION_COUNT, MISSION_REQUEST_INT gives
 * MISSION_ITEM_INT and the older MISSION_REQUEST gives MISSION_ITEM; seq 0 is home; both are
 * DENIED while an upload runs;</li>
 * <li>MISSION_CLEAR_ALL: ACCEPTED, or ERROR during an upload.</li>
 * </ul>
 * Single-threaded: its owner serialises calls.
 */
public final class MissionProtocol {

    /** Re-request an item after this long without one [ns] (1000 ms + stream slowdown 0). */
    public static final long REREQUEST_NANOS = 1_000_000_000L;
    /** Give an upload up after this long without an item [ns] ({@code upload_timeout_ms}). */
    public static final long TIMEOUT_NANOS = 8_000_000_000L;

    private static final int MISSION = 0;
    private static final int ALL = 255;

    private final MissionStore store;
    private final Supplier<MissionItem> home;
    private final IntSupplier currentSeq;
    private final Consumer<Sender> onChanged;

    private boolean receiving;
    private Sender uploader;
    private int requestNext;
    private int requestLast;
    private long lastReceive;
    private long lastRequest;

    /**
     * Creates the protocol over {@code store}.
     *
     * @param store the mission storage
     * @param home the live home, what a download returns at seq 0
     * @param currentSeq the item being flown, flagged {@code current} in a download
     * @param onChanged told after an upload completed or a clear, with who did it
     */
    public MissionProtocol(MissionStore store, Supplier<MissionItem> home, IntSupplier currentSeq,
            Consumer<Sender> onChanged) {
        this.store = store;
        this.home = home;
        this.currentSeq = currentSeq;
        this.onChanged = onChanged;
    }

    /** Tells whether an upload is under way. */
    public boolean receiving() {
        return receiving;
    }

    /** Handles MISSION_COUNT. */
    public void onCount(Sender from, int count, int missionType, long now) {
        if (missionType != MISSION) {
            ack(from, MavMissionResult.MAV_MISSION_UNSUPPORTED, missionType);
            return;
        }
        if (receiving && !from.sameAs(uploader)) {
            ack(from, MavMissionResult.MAV_MISSION_DENIED, missionType);
            return;
        }
        receiving = false;
        if (count > MissionStore.CAPACITY) {
            ack(from, MavMissionResult.MAV_MISSION_NO_SPACE, missionType);
            from.link().send(text(MavSeverity.MAV_SEVERITY_WARNING, "Only "
                    + MissionStore.CAPACITY + " items are supported"));
            return;
        }
        store.truncate(count);
        if (count == 0) {
            complete(from);
            return;
        }
        receiving = true;
        uploader = from;
        requestNext = 0;
        requestLast = count - 1;
        lastReceive = now;
        request(now);
    }

    /**
     * Handles a MISSION_ITEM_INT (or a MISSION_ITEM, already converted) that is part of an
     * upload (a {@code current} of 2 or 3 is a guided request, which the vehicle handles).
     */
    public void onItem(Sender from, int seq, MissionItemCodec.Wire item, int missionType,
            long now) {
        if (missionType != MISSION) {
            ack(from, MavMissionResult.MAV_MISSION_UNSUPPORTED, missionType);
            return;
        }
        if (!receiving) {
            ack(from, MavMissionResult.MAV_MISSION_ERROR, missionType);
            return;
        }
        if (seq != requestNext) {
            ack(from, MavMissionResult.MAV_MISSION_INVALID_SEQUENCE, missionType);
            return;
        }
        if (from.systemId() != uploader.systemId()
                || from.componentId() != uploader.componentId()) {
            ack(from, MavMissionResult.MAV_MISSION_DENIED, missionType);
            return;
        }
        MissionItemCodec.Stored stored = MissionItemCodec.store(item);
        if (!stored.accepted() || !store.put(seq, stored.item())) {
            ack(from, stored.accepted() ? MavMissionResult.MAV_MISSION_ERROR : stored.result(),
                    missionType);
            receiving = false;
            uploader = null;
            return;
        }
        lastReceive = now;
        requestNext++;
        if (requestNext > requestLast) {
            complete(from);
            return;
        }
        request(now);
    }

    /** Handles MISSION_REQUEST_LIST. */
    public void onRequestList(Sender from, int missionType) {
        if (missionType != MISSION) {
            ack(from, MavMissionResult.MAV_MISSION_UNSUPPORTED, missionType);
            return;
        }
        if (receiving) {
            ack(from, MavMissionResult.MAV_MISSION_DENIED, missionType);
            return;
        }
        from.link().send(count(from));
    }

    /**
     * Handles MISSION_REQUEST_INT ({@code asInt}) or MISSION_REQUEST: the item, or for a seq
     * past the end MISSION_COUNT (to "educate the GCS") and MISSION_ACK ERROR.
     */
    public void onRequest(Sender from, int seq, int missionType, boolean asInt) {
        if (missionType != MISSION) {
            ack(from, MavMissionResult.MAV_MISSION_UNSUPPORTED, missionType);
            return;
        }
        if (receiving) {
            ack(from, MavMissionResult.MAV_MISSION_DENIED, missionType);
            return;
        }
        if (seq != 0 && seq >= store.count() || seq < 0) {
            from.link().send(count(from));
            ack(from, MavMissionResult.MAV_MISSION_ERROR, missionType);
            return;
        }
        MissionItem item = seq == 0 ? home.get() : store.get(seq).orElseThrow();
        MissionItemInt out = toWire(from, seq, item, seq != 0 && seq == currentSeq.getAsInt());
        from.link().send(asInt ? out : MissionMessages.asFloatItem(out));
    }

    /** Handles MISSION_CLEAR_ALL. */
    public void onClearAll(Sender from, int missionType) {
        if (missionType != MISSION && missionType != ALL) {
            ack(from, MavMissionResult.MAV_MISSION_UNSUPPORTED, missionType);
            return;
        }
        if (receiving) {
            ack(from, MavMissionResult.MAV_MISSION_ERROR, MISSION);
            return;
        }
        store.clear();
        ack(from, MavMissionResult.MAV_MISSION_ACCEPTED, MISSION);
        onChanged.accept(from);
    }

    /** Re-requests or times the upload out; call it often (the vehicle's update loop). */
    public void tick(long now) {
        if (!receiving) {
            return;
        }
        if (now - lastReceive > TIMEOUT_NANOS) {
            receiving = false;
            uploader.link().send(text(MavSeverity.MAV_SEVERITY_WARNING,
                    "Mission upload timeout"));
            ack(uploader, MavMissionResult.MAV_MISSION_OPERATION_CANCELLED, MISSION);
            uploader = null;
            return;
        }
        if (now - lastRequest > REREQUEST_NANOS) {
            request(now);
        }
    }

    private void complete(Sender from) {
        receiving = false;
        uploader = null;
        from.link().send(text(MavSeverity.MAV_SEVERITY_INFO, "Flight plan received"));
        ack(from, MavMissionResult.MAV_MISSION_ACCEPTED, MISSION);
        onChanged.accept(from);
    }

    private void request(long now) {
        lastRequest = now;
        uploader.link().send(MissionRequest.builder().targetSystem(uploader.systemId())
                .targetComponent(uploader.componentId()).seq(requestNext)
                .missionType(MavMissionType.MAV_MISSION_TYPE_MISSION).build());
    }

    private MissionCount count(Sender to) {
        return MissionCount.builder().targetSystem(to.systemId())
                .targetComponent(to.componentId()).count(store.count())
                .missionType(MavMissionType.MAV_MISSION_TYPE_MISSION).build();
    }

    private static void ack(Sender to, MavMissionResult result, int missionType) {
        to.link().send(MissionMessages.ack(to, result, missionType));
    }

    private static MissionItemInt toWire(Sender to, int seq, MissionItem i, boolean current) {
        return MissionItemInt.builder().targetSystem(to.systemId())
                .targetComponent(to.componentId()).seq(seq)
                .frame(EnumValue.create(MavFrame.class, i.frame()))
                .command(EnumValue.create(MavCmd.class, i.command()))
                .current(current ? 1 : 0).autocontinue(1).param1(i.param1()).param2(i.param2())
                .param3(i.param3()).param4(i.param4()).x(i.x()).y(i.y()).z(i.z())
                .missionType(MavMissionType.MAV_MISSION_TYPE_MISSION).build();
    }

    private static Statustext text(MavSeverity severity, String text) {
        return StatusText.of(severity, text);
    }
}
