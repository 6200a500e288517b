package org.mbcap.uav.mavlink;

import io.dronefleet.mavlink.common.MavMissionType;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.common.MissionRequestInt;
import io.dronefleet.mavlink.common.MissionRequestList;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.function.Predicate;

/**
 * Downloads the vehicle's mission (mavlink-notes §2.6): MISSION_REQUEST_LIST, its
 * MISSION_COUNT, then MISSION_REQUEST_INT for each item in turn, and a final MISSION_ACK.
 * Each step is repeated after 1.5 s without an answer, five times at most.
 */
final class MissionDownload implements MissionTransfer {

    private static final long RETRY_NANOS = 1_500_000_000L;
    private static final int MAX_TRIES = 5;

    private final VehicleId vehicle;
    private final Predicate<Object> out;
    private final CompletableFuture<List<MavMissionItem>> result = new CompletableFuture<>();
    private final List<MavMissionItem> items = new ArrayList<>();
    private int count = -1;
    private long lastSent;
    private int tries;
    private boolean finished;

    MissionDownload(VehicleId vehicle, Predicate<Object> out) {
        this.vehicle = vehicle;
        this.out = out;
    }

    /** Returns the result: the items, home first, or a {@link MissionTransferException}. */
    CompletableFuture<List<MavMissionItem>> result() {
        return result;
    }

    @Override
    public void start(long now, List<Runnable> done) {
        requestNext(now, true);
    }

    @Override
    public void onMessage(Object payload, long now, List<Runnable> done) {
        if (finished) {
            return;
        }
        if (payload instanceof MissionCount c && count < 0
                && MissionMessages.isMission(c.missionType())) {
            count = c.count();
            nextOrFinish(now, done);
        } else if (payload instanceof MissionItemInt item && count >= 0
                && MissionMessages.isMission(item.missionType())
                && item.seq() == items.size()) {
            items.add(MissionMessages.fromItemInt(item));
            nextOrFinish(now, done);
        }
    }

    @Override
    public void tick(long now, List<Runnable> done) {
        if (finished || now - lastSent < RETRY_NANOS) {
            return;
        }
        if (tries >= MAX_TRIES) {
            fail(count < 0 ? "no MISSION_COUNT after " + tries + " MISSION_REQUEST_LISTs"
                    : "no MISSION_ITEM_INT " + items.size() + " after " + tries + " requests",
                    done);
        } else {
            requestNext(now, false);
        }
    }

    @Override
    public void fail(String reason, List<Runnable> done) {
        if (!finished) {
            finished = true;
            done.add(() -> result.completeExceptionally(new MissionTransferException(
                    "mission download failed: " + reason)));
        }
    }

    @Override
    public boolean finished() {
        return finished;
    }

    private void nextOrFinish(long now, List<Runnable> done) {
        if (items.size() < count) {
            requestNext(now, true);
            return;
        }
        finished = true;
        out.test(MissionMessages.ack(vehicle, MissionMessages.ACCEPTED));
        List<MavMissionItem> copy = List.copyOf(items);
        done.add(() -> result.complete(copy));
    }

    private void requestNext(long now, boolean fresh) {
        tries = fresh ? 1 : tries + 1;
        lastSent = now;
        if (count < 0) {
            out.test(MissionRequestList.builder()
                    .targetSystem(vehicle.systemId())
                    .targetComponent(vehicle.componentId())
                    .missionType(MavMissionType.MAV_MISSION_TYPE_MISSION)
                    .build());
        } else {
            out.test(MissionRequestInt.builder()
                    .targetSystem(vehicle.systemId())
                    .targetComponent(vehicle.componentId())
                    .seq(items.size())
                    .missionType(MavMissionType.MAV_MISSION_TYPE_MISSION)
                    .build());
        }
    }
}
