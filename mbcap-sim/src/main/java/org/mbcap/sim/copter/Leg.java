package org.mbcap.sim.copter;

import java.util.Optional;
import org.mbcap.geo.UtmPoint;

/**
 * One item of a {@link CopterMission}, with the sequence number the autopilot reports in
 * MISSION_ITEM_REACHED (home is 0, the take-off 1; mavlink-notes §2.6).
 *
 * @param kind what the copter does
 * @param seq autopilot sequence number, at least 1
 * @param point where: the waypoint, or the landing point of a LAND with coordinates; empty
 *     for TAKEOFF, RETURN_TO_LAUNCH and a LAND where the copter is
 * @param altitude take-off altitude, z in the run's plane [m]; 0 for the other kinds
 * @param holdSeconds how long a WAYPOINT holds at its point before it counts as reached [s]
 */
public record Leg(LegKind kind, int seq, Optional<UtmPoint> point, double altitude,
        double holdSeconds) {

    /** Checks that the leg has what its kind needs. */
    public Leg {
        if (kind == null || point == null) {
            throw new IllegalArgumentException("kind and point are required");
        }
        if (seq < 1) {
            throw new IllegalArgumentException("mission items start at seq 1 (0 is home): "
                    + seq);
        }
        if (!Double.isFinite(altitude) || !(holdSeconds >= 0) || Double.isInfinite(holdSeconds)) {
            throw new IllegalArgumentException("altitude must be finite and hold >= 0: "
                    + altitude + ", " + holdSeconds);
        }
        boolean positioned = kind == LegKind.WAYPOINT || kind == LegKind.SPLINE_WAYPOINT;
        if (positioned && point.isEmpty()) {
            throw new IllegalArgumentException(kind + " needs a point");
        }
        if ((kind == LegKind.TAKEOFF || kind == LegKind.RETURN_TO_LAUNCH) && point.isPresent()) {
            throw new IllegalArgumentException(kind + " takes no point");
        }
    }

    /** Returns a take-off to altitude {@code z} (in the run's plane). */
    public static Leg takeoff(int seq, double z) {
        return new Leg(LegKind.TAKEOFF, seq, Optional.empty(), z, 0);
    }

    /** Returns a waypoint with no hold. */
    public static Leg waypoint(int seq, UtmPoint point) {
        return waypoint(seq, point, 0);
    }

    /** Returns a waypoint that holds {@code holdSeconds} at {@code point}. */
    public static Leg waypoint(int seq, UtmPoint point, double holdSeconds) {
        return new Leg(LegKind.WAYPOINT, seq, Optional.of(point), 0, holdSeconds);
    }

    /** Returns a spline waypoint (flown as a straight waypoint). */
    public static Leg splineWaypoint(int seq, UtmPoint point, double holdSeconds) {
        return new Leg(LegKind.SPLINE_WAYPOINT, seq, Optional.of(point), 0, holdSeconds);
    }

    /** Returns a landing where the copter is (at the previous point). */
    public static Leg land(int seq) {
        return new Leg(LegKind.LAND, seq, Optional.empty(), 0, 0);
    }

    /** Returns a landing at {@code point} (its z is ignored: the copter flies there level). */
    public static Leg landAt(int seq, UtmPoint point) {
        return new Leg(LegKind.LAND, seq, Optional.of(point), 0, 0);
    }

    /** Returns a return to launch. */
    public static Leg returnToLaunch(int seq) {
        return new Leg(LegKind.RETURN_TO_LAUNCH, seq, Optional.empty(), 0, 0);
    }

    /** Tells whether the copter flies this leg as a waypoint. */
    public boolean isWaypoint() {
        return kind == LegKind.WAYPOINT || kind == LegKind.SPLINE_WAYPOINT;
    }
}
