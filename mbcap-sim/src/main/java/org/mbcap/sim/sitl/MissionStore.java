package org.mbcap.sim.sitl;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

/**
 * The vehicle's mission storage, AP_Mission's command list: slot 0 is home (what a download
 * returns there is the live home, {@link MissionProtocol}), the items follow from seq 1.
 * Uploads change it in place as items arrive, as ArduPilot's does. Single-threaded.
 */
public final class MissionStore {

    /** The most items the store holds, home included (SITL's storage holds about 700). */
    public static final int CAPACITY = 700;

    private final List<MissionItem> items = new ArrayList<>();

    /** Creates a store holding only the home slot. */
    public MissionStore(MissionItem homeSlot) {
        items.add(homeSlot);
    }

    /** Returns the number of commands, home included (MISSION_COUNT's count). */
    public int count() {
        return items.size();
    }

    /** Returns the item at {@code seq}, if stored. */
    public Optional<MissionItem> get(int seq) {
        return seq >= 0 && seq < items.size() ? Optional.of(items.get(seq)) : Optional.empty();
    }

    /** Returns the items after home, in order (seq 1 first). */
    public List<MissionItem> items() {
        return List.copyOf(items.subList(1, items.size()));
    }

    /** Keeps only the first {@code count} commands (AP_Mission::truncate), home always. */
    public void truncate(int count) {
        while (items.size() > Math.max(1, count)) {
            items.remove(items.size() - 1);
        }
    }

    /**
     * Replaces the item at {@code seq} or appends it at the end; false when {@code seq} is past
     * the end.
     */
    public boolean put(int seq, MissionItem item) {
        if (seq < items.size()) {
            items.set(seq, item);
            return true;
        }
        if (seq == items.size() && seq < CAPACITY) {
            items.add(item);
            return true;
        }
        return false;
    }

    /** Clears every item but home. */
    public void clear() {
        truncate(1);
    }
}
