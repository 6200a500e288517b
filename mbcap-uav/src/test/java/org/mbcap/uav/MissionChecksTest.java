package org.mbcap.uav;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mbcap.geo.GeoPoint;
import org.mbcap.mission.Mission;
import org.mbcap.mission.MissionCommand;
import org.mbcap.mission.MissionFrame;
import org.mbcap.mission.MissionItem;

/** Issue 23, item 10: missions the jar refuses, each with one line naming the item. */
class MissionChecksTest {

    private static final GeoPoint HOME = new GeoPoint(39.482594, -0.346265, 20);

    private static MissionItem waypoint(double lat, double lon, double alt) {
        return MissionItem.of(MissionCommand.WAYPOINT, MissionFrame.GLOBAL_RELATIVE_ALT,
                new GeoPoint(lat, lon, alt));
    }

    private static Mission mission(MissionItem... items) {
        return new Mission(List.of(items));
    }

    @Test
    void aGoodMissionPasses() {
        Mission m = mission(MissionItem.of(MissionCommand.TAKEOFF,
                MissionFrame.GLOBAL_RELATIVE_ALT, new GeoPoint(0, 0, 10)),
                waypoint(39.4830, -0.3460, 10), MissionItem.of(MissionCommand.LAND,
                        MissionFrame.GLOBAL_RELATIVE_ALT, new GeoPoint(0, 0, 0)));
        assertThat(MissionChecks.check(m)).isEmpty();
        assertThat(MissionChecks.check(m, HOME)).isEmpty();
    }

    @Test
    void farAwayBelowGroundAndNullIslandWaypointsAreRefused() {
        assertThat(MissionChecks.check(mission(waypoint(39.483, -0.346, 10),
                waypoint(-33.86, 151.21, 10)), HOME)).get().asString()
                .startsWith("item 2 lies 17").contains("km from the home 39.482594,-0.346265");
        assertThat(MissionChecks.check(mission(waypoint(39.483, -0.346, -50))))
                .contains("item 1: -50.0 m, below the ground (its altitude is relative to home "
                        + "or terrain)");
        assertThat(MissionChecks.check(mission(waypoint(39.483, -0.346, 10),
                waypoint(0, 0, 10)))).get().asString()
                .startsWith("item 2: a waypoint at latitude 0, longitude 0");
        MissionItem amsl = MissionItem.of(MissionCommand.WAYPOINT, MissionFrame.GLOBAL,
                new GeoPoint(39.483, -0.346, 5));
        assertThat(MissionChecks.check(mission(amsl), HOME)).contains(
                "item 1: 5.0 m above sea level, below the home's 20.0 m");
    }

    @Test
    void aMissionMavlinkCannotCountIsRefusedNotCut() {
        List<MissionItem> items = new ArrayList<>();
        for (int i = 0; i < 65_535; i++) {
            items.add(waypoint(39.483, -0.346, 10));
        }
        assertThat(MissionChecks.check(new Mission(items))).contains("65535 items, more than "
                + "the 65534 MAVLink can upload (nothing is cut off: split the mission)");
        assertThat(MissionChecks.check(new Mission(items.subList(0, 65_534)))).isEmpty();
    }
}
