package org.mbcap.sim.copter;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.mbcap.geo.UtmPoint;

/**
 * The mission as the virtual copter flies it, in the run's UTM plane (z = metres above the
 * run's reference altitude): the home point (seq 0, where the copter stands and the ground
 * level of the run) and the legs in flight order, the take-off usually first (mavlink-notes
 * §2.6: "Item 0 is home", execution starts at 1).
 *
 * @param home where the copter starts; its z is the ground
 * @param legs the mission items, sequence numbers strictly increasing
 */
public record CopterMission(UtmPoint home, List<Leg> legs) {

    /** MAV_CMD_NAV_WAYPOINT. */
    public static final int NAV_WAYPOINT = 16;
    /** MAV_CMD_NAV_RETURN_TO_LAUNCH. */
    public static final int NAV_RETURN_TO_LAUNCH = 20;
    /** MAV_CMD_NAV_LAND. */
    public static final int NAV_LAND = 21;
    /** MAV_CMD_NAV_TAKEOFF. */
    public static final int NAV_TAKEOFF = 22;
    /** MAV_CMD_NAV_SPLINE_WAYPOINT. */
    public static final int NAV_SPLINE_WAYPOINT = 82;
    /** MAV_CMD_NAV_LOITER_UNLIM. */
    public static final int NAV_LOITER_UNLIM = 17;
    /** MAV_CMD_NAV_LOITER_TURNS. */
    public static final int NAV_LOITER_TURNS = 18;
    /** MAV_CMD_NAV_LOITER_TIME. */
    public static final int NAV_LOITER_TIME = 19;
    /** MAV_CMD_NAV_DELAY. */
    public static final int NAV_DELAY = 93;
    /** MAV_CMD_DO_CHANGE_SPEED. */
    public static final int DO_CHANGE_SPEED = 178;

    /**
     * One mission item as plain data, the way a mission file or a MISSION_ITEM carries it,
     * once the integrator has put its coordinates into the run's UTM plane.
     *
     * @param seq sequence number (home is 0 and is not an item)
     * @param command the MAV_CMD number
     * @param param1 hold time [s] for waypoints and loiters, turns for NAV_LOITER_TURNS,
     *     seconds for NAV_DELAY, the speed type for DO_CHANGE_SPEED
     * @param param2 the speed [m/s] for DO_CHANGE_SPEED, ignored otherwise
     * @param param3 the radius [m] for NAV_LOITER_TURNS (negative: counter-clockwise; 0:
     *     CIRCLE_RADIUS), ignored otherwise
     * @param position the item's point in UTM; for a take-off only z (the altitude) is used;
     *     empty when the item has no coordinates (a LAND at the current position)
     */
    public record Item(int seq, int command, double param1, double param2, double param3,
            Optional<UtmPoint> position) {
        /** Checks the fields are present. */
        public Item {
            if (position == null) {
                throw new IllegalArgumentException("position is required (may be empty)");
            }
        }

        /** Creates an item whose param2 and param3 do not matter. */
        public Item(int seq, int command, double param1, Optional<UtmPoint> position) {
            this(seq, command, param1, 0, 0, position);
        }
    }

    /** Checks the home point and that sequence numbers increase. */
    public CopterMission {
        if (home == null || legs == null) {
            throw new IllegalArgumentException("home and legs are required");
        }
        legs = List.copyOf(legs);
        for (int i = 1; i < legs.size(); i++) {
            if (legs.get(i).seq() <= legs.get(i - 1).seq()) {
                throw new IllegalArgumentException("mission seq numbers must increase: "
                        + legs.get(i - 1).seq() + " then " + legs.get(i).seq());
            }
        }
    }

    /**
     * Builds a mission from MAVLink-style items: NAV_TAKEOFF (22; altitude from the
     * position's z), NAV_WAYPOINT (16; param1 = hold seconds), NAV_SPLINE_WAYPOINT (82), NAV_LAND
     * (21; at its position if it has one), NAV_RETURN_TO_LAUNCH (20), the loiters (17 for
     * ever, 18 circles, 19 param1 seconds), NAV_DELAY (93) and DO_CHANGE_SPEED (178). Other
     * commands (camera, ROI, ...) are skipped: they do not move the copter. Items need not be
     * sorted.
     *
     * @throws IllegalArgumentException if a waypoint or take-off has no position, or two items
     *     share a sequence number
     */
    public static CopterMission fromItems(UtmPoint home, List<Item> items) {
        List<Item> sorted = new ArrayList<>(items);
        sorted.sort((a, b) -> Integer.compare(a.seq(), b.seq()));
        List<Leg> legs = new ArrayList<>();
        for (Item item : sorted) {
            switch (item.command()) {
                case NAV_TAKEOFF -> legs.add(Leg.takeoff(item.seq(), required(item).z()));
                case NAV_WAYPOINT -> legs.add(Leg.waypoint(item.seq(), required(item),
                        Math.max(0, item.param1())));
                case NAV_SPLINE_WAYPOINT -> legs.add(Leg.splineWaypoint(item.seq(),
                        required(item), Math.max(0, item.param1())));
                case NAV_LAND -> legs.add(item.position().map(p -> Leg.landAt(item.seq(), p))
                        .orElseGet(() -> Leg.land(item.seq())));
                case NAV_RETURN_TO_LAUNCH -> legs.add(Leg.returnToLaunch(item.seq()));
                case NAV_LOITER_TIME -> legs.add(Leg.loiter(item.seq(), required(item),
                        Math.max(0, item.param1())));
                case NAV_LOITER_UNLIM -> legs.add(Leg.loiter(item.seq(), required(item),
                        Double.POSITIVE_INFINITY));
                case NAV_LOITER_TURNS -> legs.add(Leg.circle(item.seq(), required(item),
                        item.param3(), Math.max(0, item.param1())));
                case NAV_DELAY -> legs.add(Leg.delay(item.seq(), Math.max(0, item.param1())));
                case DO_CHANGE_SPEED -> {
                    int type = (int) item.param1();
                    // ArduCopter's do_change_speed ignores a speed <= 0 and unknown types.
                    if (item.param2() > 0 && type == item.param1() && type >= 0 && type <= 3) {
                        legs.add(Leg.speed(item.seq(), type, item.param2()));
                    }
                }
                default -> {
                    // DO_* and CONDITION_* items do not move the copter.
                }
            }
        }
        return new CopterMission(home, legs);
    }

    /**
     * Builds the usual MBCAP mission: take-off at home to altitude {@code takeoffZ} (seq 1),
     * then {@code waypoints} (seq 2, 3, ...), then a LAND at the last one if {@code landAtEnd}.
     */
    public static CopterMission simple(UtmPoint home, double takeoffZ, List<UtmPoint> waypoints,
            boolean landAtEnd) {
        List<Leg> legs = new ArrayList<>();
        legs.add(Leg.takeoff(1, takeoffZ));
        int seq = 2;
        for (UtmPoint p : waypoints) {
            legs.add(Leg.waypoint(seq++, p));
        }
        if (landAtEnd) {
            legs.add(Leg.land(seq));
        }
        return new CopterMission(home, legs);
    }

    private static UtmPoint required(Item item) {
        return item.position().orElseThrow(() -> new IllegalArgumentException(
                "mission item " + item.seq() + " (command " + item.command()
                        + ") needs a position"));
    }

    /** Returns the sequence number of the last leg, or 0 for an empty mission. */
    public int lastSeq() {
        return legs.isEmpty() ? 0 : legs.get(legs.size() - 1).seq();
    }

    /** Tells whether the mission can start on the ground: its first leg is a take-off. */
    public boolean startsWithTakeoff() {
        return !legs.isEmpty() && legs.get(0).kind() == LegKind.TAKEOFF;
    }
}
