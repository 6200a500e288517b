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
 * @param holdSeconds how long a WAYPOINT, LOITER or DELAY holds before it counts as reached
 *     [s]; infinite only for a LOITER (NAV_LOITER_UNLIM)
 * @param value a CIRCLE's radius [m] (negative: counter-clockwise), a SPEED's speed [m/s]; 0
 *     for the other kinds
 * @param count a CIRCLE's turns, a SPEED's speed type; 0 for the other kinds
 */
public record Leg(LegKind kind, int seq, Optional<UtmPoint> point, double altitude,
        double holdSeconds, double value, double count) {

    /** Checks that the leg has what its kind needs. */
    public Leg {
        if (kind == null || point == null) {
            throw new IllegalArgumentException("kind and point are required");
        }
        if (seq < 1) {
            throw new IllegalArgumentException("mission items start at seq 1 (0 is home): "
                    + seq);
        }
        boolean forever = kind == LegKind.LOITER && holdSeconds == Double.POSITIVE_INFINITY;
        if (!Double.isFinite(altitude) || !(holdSeconds >= 0)
                || (Double.isInfinite(holdSeconds) && !forever)) {
            throw new IllegalArgumentException("altitude must be finite and hold >= 0: "
                    + altitude + ", " + holdSeconds);
        }
        if (!Double.isFinite(value) || !(count >= 0) || Double.isInfinite(count)) {
            throw new IllegalArgumentException("value must be finite and count >= 0: "
                    + value + ", " + count);
        }
        boolean positioned = kind == LegKind.WAYPOINT || kind == LegKind.SPLINE_WAYPOINT
                || kind == LegKind.LOITER || kind == LegKind.CIRCLE;
        if (positioned && point.isEmpty()) {
            throw new IllegalArgumentException(kind + " needs a point");
        }
        if ((kind == LegKind.TAKEOFF || kind == LegKind.RETURN_TO_LAUNCH
                || kind == LegKind.DELAY || kind == LegKind.SPEED) && point.isPresent()) {
            throw new IllegalArgumentException(kind + " takes no point");
        }
    }

    /** Creates a leg of a kind that has no radius, turns or speed. */
    public Leg(LegKind kind, int seq, Optional<UtmPoint> point, double altitude,
            double holdSeconds) {
        this(kind, seq, point, altitude, holdSeconds, 0, 0);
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

    /**
     * Returns a loiter at {@code point} for {@code holdSeconds}, for ever when infinite
     * (NAV_LOITER_TIME, NAV_LOITER_UNLIM).
     */
    public static Leg loiter(int seq, UtmPoint point, double holdSeconds) {
        return new Leg(LegKind.LOITER, seq, Optional.of(point), 0, holdSeconds);
    }

    /**
     * Returns {@code turns} circles around {@code centre} at radius |{@code radius}|,
     * counter-clockwise when negative (NAV_LOITER_TURNS).
     */
    public static Leg circle(int seq, UtmPoint centre, double radius, double turns) {
        return new Leg(LegKind.CIRCLE, seq, Optional.of(centre), 0, 0, radius, turns);
    }

    /** Returns a hold where the copter is for {@code seconds} (NAV_DELAY). */
    public static Leg delay(int seq, double seconds) {
        return new Leg(LegKind.DELAY, seq, Optional.empty(), 0, seconds);
    }

    /** Returns a change to {@code speed} m/s of speed type {@code type} (DO_CHANGE_SPEED). */
    public static Leg speed(int seq, int type, double speed) {
        return new Leg(LegKind.SPEED, seq, Optional.empty(), 0, 0, speed, type);
    }

    /** Tells whether the copter flies this leg as a waypoint. */
    public boolean isWaypoint() {
        return kind == LegKind.WAYPOINT || kind == LegKind.SPLINE_WAYPOINT;
    }

    /**
     * Tells whether a waypoint before this leg turns onto it without stopping: ArduCopter's
     * {@code set_next_wp} blends into a waypoint or a loiter at a point.
     */
    public boolean blendsIn() {
        return isWaypoint() || kind == LegKind.LOITER;
    }
}
