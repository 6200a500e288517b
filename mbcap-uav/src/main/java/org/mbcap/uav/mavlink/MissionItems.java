package org.mbcap.uav.mavlink;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import org.mbcap.geo.GeoPoint;
import org.mbcap.mission.Mission;
import org.mbcap.mission.MissionItem;

/**
 * Turns a mission file's {@link Mission} into the items ArduPilot is sent, and compares an
 * upload with what the flight controller gives back.
 */
public final class MissionItems {

    private static final int FRAME_GLOBAL = 0;
    private static final int FRAME_MISSION = 2;
    private static final int FRAME_RELATIVE = 3;
    private static final int FRAME_TERRAIN = 10;
    private static final int NAV_WAYPOINT = 16;

    private MissionItems() {
    }

    /**
     * Returns the items to upload: a home placeholder at seq 0 (ArduPilot keeps its own home
     * there and starts at item 1, mavlink-notes §2.6), then the mission's items. Frames are
     * sent without the _INT suffix (GLOBAL_RELATIVE_ALT, 3, as MAVProxy sends them; 3.5.7
     * refused 6), with x, y in degE7.
     */
    public static List<MavMissionItem> forUpload(Mission mission, GeoPoint home) {
        List<MavMissionItem> items = new ArrayList<>();
        items.add(new MavMissionItem(0, FRAME_GLOBAL, NAV_WAYPOINT, 0, 0, 0, 0,
                degE7(home.latitudeDeg()), degE7(home.longitudeDeg()), (float) home.altitude(),
                true));
        int seq = 1;
        for (MissionItem item : mission.items()) {
            GeoPoint p = item.position();
            items.add(new MavMissionItem(seq++, frame(item), item.command().id(),
                    (float) item.param1(), (float) item.param2(), (float) item.param3(),
                    (float) item.param4(), degE7(p.latitudeDeg()), degE7(p.longitudeDeg()),
                    (float) p.altitude(), item.autocontinue()));
        }
        return items;
    }

    /**
     * Returns the first difference between an upload and the download that followed, or empty
     * if the flight controller holds the same path: the same number of items, and from seq 1
     * on (seq 0 is the vehicle's home) the same commands, frames and positions (altitudes to
     * 1 cm, which is how ArduPilot stores them). Parameters are not compared: ArduPilot packs
     * some of them into fewer bits.
     */
    public static Optional<String> difference(List<MavMissionItem> uploaded,
            List<MavMissionItem> downloaded) {
        if (uploaded.size() != downloaded.size()) {
            return Optional.of("the flight controller holds " + downloaded.size()
                    + " items, " + uploaded.size() + " were uploaded");
        }
        for (int i = 1; i < uploaded.size(); i++) {
            MavMissionItem u = uploaded.get(i);
            MavMissionItem d = downloaded.get(i);
            if (u.command() != d.command() || u.frame() != d.frame() || u.x() != d.x()
                    || u.y() != d.y() || Math.abs(u.z() - d.z()) > 0.011f) {
                return Optional.of(String.format(Locale.ROOT, "item %d differs: uploaded "
                        + "command %d frame %d at %d,%d,%.2f; the flight controller holds "
                        + "command %d frame %d at %d,%d,%.2f", i, u.command(), u.frame(), u.x(),
                        u.y(), u.z(), d.command(), d.frame(), d.x(), d.y(), d.z()));
            }
        }
        return Optional.empty();
    }

    private static int frame(MissionItem item) {
        if (!item.hasCoordinates() && item.frame() == org.mbcap.mission.MissionFrame.MISSION) {
            return FRAME_MISSION;
        }
        return switch (item.frame()) {
            case GLOBAL, GLOBAL_INT -> FRAME_GLOBAL;
            case MISSION -> FRAME_MISSION;
            case GLOBAL_RELATIVE_ALT, GLOBAL_RELATIVE_ALT_INT -> FRAME_RELATIVE;
            case GLOBAL_TERRAIN_ALT, GLOBAL_TERRAIN_ALT_INT -> FRAME_TERRAIN;
        };
    }

    private static int degE7(double degrees) {
        return (int) Math.round(degrees * 1e7);
    }
}
