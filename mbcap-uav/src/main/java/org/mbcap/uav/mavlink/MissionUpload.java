package org.mbcap.uav.mavlink;

import io.dronefleet.mavlink.common.MavMissionType;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.MissionRequestInt;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.function.Predicate;

/**
 * Uploads a mission the way ArduPilot expects (mavlink-notes §2.6): MISSION_COUNT, then one
 * MISSION_ITEM_INT for every MISSION_REQUEST <em>or</em> MISSION_REQUEST_INT the vehicle sends
 * (ArduPilot sends only the former), until its MISSION_ACK.
 *
 * <p>Retries and timeouts mirror the vehicle's: MISSION_COUNT is sent again when no request
 * follows within 1.5 s, and after the last item when no ACK follows (a lost ACK; a new COUNT
 * restarts the upload), five times at most; an upload with no request for 8 s fails, as the
 * vehicle cancels it then. An INVALID_SEQUENCE answer is not final (the vehicle asks again);
 * any other refusal is, and its MAV_MISSION_RESULT name is the failure's reason.
 */
final class MissionUpload implements MissionTransfer {

    private static final long COUNT_RETRY_NANOS = 1_500_000_000L;
    private static final long ITEM_TIMEOUT_NANOS = 8_000_000_000L;
    private static final int MAX_COUNTS = 5;

    private final VehicleId vehicle;
    private final List<MavMissionItem> items;
    private final Predicate<Object> out;
    private final CompletableFuture<UploadReport> result = new CompletableFuture<>();
    private long started;
    private long lastActivity;
    private boolean requested;
    private int highestSent = -1;
    private int counts;
    private int plainRequests;
    private int intRequests;
    private boolean finished;

    MissionUpload(VehicleId vehicle, List<MavMissionItem> items, Predicate<Object> out) {
        this.vehicle = vehicle;
        this.items = List.copyOf(items);
        this.out = out;
    }

    /** Returns the result: the report, or a {@link MissionTransferException}. */
    CompletableFuture<UploadReport> result() {
        return result;
    }

    @Override
    public void start(long now, List<Runnable> done) {
        started = now;
        sendCount(now);
    }

    @Override
    public void onMessage(Object payload, long now, List<Runnable> done) {
        if (finished) {
            return;
        }
        if (payload instanceof MissionRequest r && MissionMessages.isMission(r.missionType())) {
            plainRequests++;
            answer(r.seq(), now);
        } else if (payload instanceof MissionRequestInt r
                && MissionMessages.isMission(r.missionType())) {
            intRequests++;
            answer(r.seq(), now);
        } else if (payload instanceof MissionAck a && MissionMessages.isMission(a.missionType())) {
            onAck(a.type().value(), now, done);
        }
    }

    @Override
    public void tick(long now, List<Runnable> done) {
        if (finished) {
            return;
        }
        boolean allSent = highestSent == items.size() - 1;
        if ((!requested || allSent) && now - lastActivity >= COUNT_RETRY_NANOS) {
            if (counts >= MAX_COUNTS) {
                fail(allSent ? "no MISSION_ACK after the last item (" + counts
                        + " MISSION_COUNTs sent)" : "no MISSION_REQUEST after " + counts
                        + " MISSION_COUNTs", done);
            } else {
                sendCount(now);
            }
        } else if (requested && now - lastActivity >= ITEM_TIMEOUT_NANOS) {
            fail("timed out: no MISSION_REQUEST for item " + (highestSent + 1) + " in 8 s", done);
        }
    }

    @Override
    public void fail(String reason, List<Runnable> done) {
        if (!finished) {
            finished = true;
            done.add(() -> result.completeExceptionally(new MissionTransferException(
                    "mission upload failed: " + reason)));
        }
    }

    @Override
    public boolean finished() {
        return finished;
    }

    private void answer(int seq, long now) {
        if (seq < 0 || seq >= items.size()) {
            return;  // not ours; the vehicle will time out or ask again
        }
        requested = true;
        lastActivity = now;
        highestSent = Math.max(highestSent, seq);
        out.test(MissionMessages.itemInt(vehicle, items.get(seq)));
    }

    private void onAck(int type, long now, List<Runnable> done) {
        if (type == MissionMessages.ACCEPTED) {
            if (highestSent == items.size() - 1) {
                finished = true;
                UploadReport report = new UploadReport(items.size(), plainRequests, intRequests,
                        counts, (now - started) / 1e9);
                done.add(() -> result.complete(report));
            }
            // An ACCEPTED before every item was asked for is a stale ACK: keep going.
        } else if (type == MissionMessages.INVALID_SEQUENCE) {
            lastActivity = now;
        } else {
            fail("the vehicle answered " + MissionMessages.resultName(type), done);
        }
    }

    private void sendCount(long now) {
        counts++;
        lastActivity = now;
        requested = false;
        highestSent = -1;
        out.test(MissionCount.builder()
                .targetSystem(vehicle.systemId())
                .targetComponent(vehicle.componentId())
                .count(items.size())
                .missionType(MavMissionType.MAV_MISSION_TYPE_MISSION)
                .build());
    }
}
